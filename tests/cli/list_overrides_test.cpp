// List elements in overrides through the real CLI: `key[index]` and `key[name]` in `trial --set`,
// `run --set` (a method's `methods.<name>.` keys and the experiment's own lists) and
// scripts/sweep.sh. The two spellings of one element are the same config (same digest, same
// results); a bad selector is a located input error that names what exists.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "cli_process.hpp"

using namespace formbench::cli_test;
namespace fs = std::filesystem;

namespace {

const std::string kSmoke = smoke_config();

/// Runs `args` with a --set per element of `sets`; the command must succeed.
CliResult run_with_sets(const std::vector<std::string>& args, const std::vector<std::string>& sets) {
  const CliResult r = run_cli(with_sets(args, sets));
  INFO(describe(r));
  REQUIRE(r.exit_code == 0);
  return r;
}

nlohmann::json trial_means(const std::vector<std::string>& sets) {
  const CliResult r = run_with_sets(
      {"trial", "--env", (source_dir() / "environments/env1.yaml").string(), "--method",
       (source_dir() / "configs/methods/fp-aw.yaml").string(), "--true-cost", "obstacle", "--steps",
       "150", "--seed", "3"},
      sets);
  return nlohmann::json::parse(r.out).at("means");
}

/// A small smoke run (20 steps, 1 trial) into `out` with `sets`; returns its manifest.
nlohmann::json small_run(const fs::path& out, const std::vector<std::string>& sets) {
  run_with_sets(small_smoke_run_args(out, {}), sets);
  return nlohmann::json::parse(slurp(out / "manifest.json"));
}

const nlohmann::json& fp_aw_basis(const nlohmann::json& manifest) {
  for (const auto& m : manifest.at("config").at("methods"))
    if (m.at("config").at("name") == "FP-AW") return m.at("config").at("planner").at("basis");
  FAIL("no FP-AW in the manifest");
  throw;
}

}  // namespace

TEST_CASE("trial --set selects a basis function by index or by name", "[cli][overrides]") {
  const nlohmann::json plain = trial_means({});
  const nlohmann::json by_index = trial_means({"planner.basis[2].zeta_per_m2=25"});
  const nlohmann::json by_name = trial_means({"planner.basis[obstacle].zeta_per_m2=25"});
  CHECK(by_name == by_index);   // bit for bit: the same config
  CHECK(by_index != plain);     // and the override reached the planner
  // A nested key of a list element by name: the neighbour reading (configs/methods: within_radius).
  const nlohmann::json nearest = trial_means({"planner.basis[protection].neighbours.kind=nearest"});
  CHECK(nearest != plain);
}

TEST_CASE("run --set on a method's list element is in the manifest's config and digest", "[cli][overrides]") {
  const fs::path root = scratch_dir("list-overrides-run");
  const nlohmann::json plain = small_run(root / "plain", {});
  const nlohmann::json by_index = small_run(root / "index", {"methods.FP-AW.planner.basis[2].zeta_per_m2=25"});
  const nlohmann::json by_name =
      small_run(root / "name", {"methods.FP-AW.planner.basis[obstacle].zeta_per_m2=25"});
  CHECK(fp_aw_basis(plain)[2].at("zeta_per_m2") == 10.0);
  CHECK(fp_aw_basis(by_index)[2].at("zeta_per_m2") == 25.0);
  CHECK(fp_aw_basis(by_index)[2].at("name") == "obstacle");
  CHECK(by_index.at("config_digest") != plain.at("config_digest"));
  CHECK(by_name.at("config_digest") == by_index.at("config_digest"));
  CHECK(slurp(root / "name/tables.csv") == slurp(root / "index/tables.csv"));
  // The folder of the plain config refuses the overridden one: the digest tells them apart.
  const CliResult mixed = run_cli({"run", kSmoke, "-q", "--set", "steps=20", "--set", "trials=1", "--set",
                                   "methods.FP-AW.planner.basis[obstacle].zeta_per_m2=25", "--out",
                                   (root / "plain").string()});
  INFO(describe(mixed));
  CHECK(mixed.exit_code == 2);
  CHECK(mixed.err.find("holds results of a different config") != std::string::npos);
}

TEST_CASE("run --set with a bad list selector exits 2 naming what exists", "[cli][overrides]") {
  const fs::path out = scratch_dir("list-overrides-bad") / "out";
  const CliResult r = run_cli({"run", kSmoke, "-q", "--set", "methods.FP.planner.basis[9].zeta_per_m2=1",
                               "--out", out.string()});
  INFO(describe(r));
  CHECK(r.exit_code == 2);
  CHECK(r.err == "formbench: error: <command line>: field 'planner.basis[9].zeta_per_m2': index 9 is out of "
                 "range: 'planner.basis' has 5 element(s) (indices 0 to 4)\n");
  const CliResult name = run_cli({"run", kSmoke, "-q", "--set", "methods.FP.planner.basis[gravity].zeta_per_m2=1",
                                  "--out", out.string()});
  INFO(describe(name));
  CHECK(name.exit_code == 2);
  CHECK(name.err.find("no element of 'planner.basis' is named 'gravity' (elements: proximity, protection, "
                      "obstacle, agent_avoidance, payload_avoidance)") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("scripts/sweep.sh sweeps a list element's key", "[cli][overrides]") {
  const fs::path root = scratch_dir("list-overrides-sweep");
  const std::string key = "methods.FP-AW.planner.basis[obstacle].zeta_per_m2";
  auto sweep = [&](const std::string& k, const std::string& log) {
    const std::string cmd = "FORMBENCH_BIN='" + std::string(FORMBENCH_BINARY) + "' bash '" +
                            (source_dir() / "scripts/sweep.sh").string() + "' -o '" + root.string() + "' -j 1 -k '" +
                            k + "' 5 25 -- --set steps=20 --set trials=1 >'" + (root / (log + ".out")).string() +
                            "' 2>'" + (root / (log + ".err")).string() + "'";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  const int code = sweep(key, "ok");
  INFO(slurp(root / "ok.err"));
  REQUIRE(code == 0);
  for (const char* value : {"5", "25"}) {
    const fs::path folder = root / (key + "=" + value);
    INFO(folder.string());
    REQUIRE(fs::is_regular_file(folder / "tables.csv"));
    CHECK(fp_aw_basis(nlohmann::json::parse(slurp(folder / "manifest.json")))[2].at("zeta_per_m2") ==
          std::stod(value));
  }
  const std::string table = slurp(root / "ok.out");
  CHECK(table.find(key + "=5 ") != std::string::npos);
  CHECK(table.find(key + "=25 ") != std::string::npos);
  // An unknown name stops the sweep with formbench's exit code 2 and its message.
  CHECK(sweep("methods.FP-AW.planner.basis[obstacl].zeta_per_m2", "bad") == 2);
  CHECK(slurp(root / "bad.err").find("no element of 'planner.basis' is named 'obstacl'") != std::string::npos);
}
