// Replay through the real CLI: `formbench trial --from DIR --run ID` rebuilds a run from the
// folder's manifest alone and checks its means against the record bit for bit: equal for every
// run of an experiment with overrides (a method's list element and the trial settings), exit 1
// naming the field for a record nudged by one ulp, exit 2 for an unknown run or folder.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "cli_process.hpp"
#include "formbench/core/checksum.hpp"

using namespace formbench::cli_test;
namespace fs = std::filesystem;

namespace {

const std::string kRun = "env1__FP-AW__obstacle__t0";

/// A smoke run of 20 steps and 1 trial into `out` with `sets`.
void replay_small_run(const fs::path& out, const std::vector<std::string>& sets) {
  const CliResult r = run_cli(small_smoke_run_args(out, sets));
  INFO(describe(r));
  REQUIRE(r.exit_code == 0);
}

const std::vector<std::string> kOverrides = {"methods.FP-AW.planner.basis[obstacle].zeta_per_m2=25",
                                             "initial_perturbation.position_m=0.03"};

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  REQUIRE(out.good());
}

nlohmann::json record(const fs::path& folder, const std::string& id) {
  return nlohmann::json::parse(slurp(folder / "runs" / (id + ".json")));
}

}  // namespace

TEST_CASE("trial --from replays every run of an overridden experiment bit for bit", "[cli][replay]") {
  const fs::path root = scratch_dir("replay-equal");
  replay_small_run(root / "plain", {});
  replay_small_run(root / "set", kOverrides);
  // The overrides change the runs: a replay that ignored the manifest's config would differ.
  CHECK(record(root / "set", kRun).at("means") != record(root / "plain", kRun).at("means"));
  CHECK(record(root / "set", "env1__FS__all__t0").at("means") !=
        record(root / "plain", "env1__FS__all__t0").at("means"));

  const nlohmann::json manifest = nlohmann::json::parse(slurp(root / "set/manifest.json"));
  REQUIRE(manifest.at("runs").size() == 6);
  for (const auto& entry : manifest.at("runs")) {
    const std::string id = entry.at("id");
    const CliResult r = run_cli({"trial", "--from", (root / "set").string(), "--run", id});
    INFO(describe(r));
    CHECK(r.exit_code == 0);
    const std::size_t means = record(root / "set", id).at("means").size();
    CHECK(r.out == "replayed " + id + ": " + std::to_string(means) + " means equal\n");
  }
}

TEST_CASE("trial --from --trace writes the trace that trial --trace writes", "[cli][replay]") {
  const fs::path root = scratch_dir("replay-trace");
  replay_small_run(root / "plain", {});
  const std::string seed = std::to_string(record(root / "plain", kRun).at("seed").get<std::uint64_t>());
  const CliResult replay = run_cli({"trial", "--from", (root / "plain").string(), "--run", kRun, "--trace",
                                    (root / "replay.csv").string()});
  INFO(describe(replay));
  REQUIRE(replay.exit_code == 0);
  const CliResult trial = run_cli({"trial", "--env", (source_dir() / "environments/env1.yaml").string(), "--method",
                                   (source_dir() / "configs/methods/fp-aw.yaml").string(), "--true-cost",
                                   "obstacle", "--steps", "20", "--seed", seed, "--experiment", smoke_config(),
                                   "--trace", (root / "trial.csv").string()});
  INFO(describe(trial));
  REQUIRE(trial.exit_code == 0);
  CHECK(slurp(root / "replay.csv").size() > 1000);
  CHECK(slurp(root / "replay.csv") == slurp(root / "trial.csv"));
  CHECK(nlohmann::json::parse(trial.out).at("means") == record(root / "plain", kRun).at("means"));
}

TEST_CASE("trial --from exits 1 naming a mean that differs from the record by one ulp", "[cli][replay]") {
  const fs::path root = scratch_dir("replay-tampered");
  replay_small_run(root / "set", kOverrides);
  fs::copy(root / "set", root / "copy", fs::copy_options::recursive);
  nlohmann::json rec = record(root / "copy", kRun);
  const double obstacle = rec.at("means").at("obstacle").get<double>();
  const double nudged = std::nextafter(obstacle, std::numeric_limits<double>::infinity());
  rec["means"]["obstacle"] = nudged;
  // With the checksum of the new content (else the record is refused as damaged, exit 2).
  write_text(root / "copy/runs" / (kRun + ".json"), formbench::with_checksum(rec).dump(1) + "\n");

  const CliResult r = run_cli({"trial", "--from", (root / "copy").string(), "--run", kRun});
  INFO(describe(r));
  CHECK(r.exit_code == 1);
  const std::string line = "means.obstacle: record " + nlohmann::json(nudged).dump() + ", replay " +
                           nlohmann::json(obstacle).dump() + "\n";
  CHECK(r.out == line + "replay of " + kRun + " differs from its record in 1 field(s)\n");
  // The untouched folder still replays equal.
  CHECK(run_cli({"trial", "--from", (root / "set").string(), "--run", kRun}).exit_code == 0);
}

TEST_CASE("trial --from: unknown run, missing folder, no manifest, edited manifest exit 2", "[cli][replay]") {
  const fs::path root = scratch_dir("replay-bad");
  replay_small_run(root / "set", kOverrides);
  const std::string folder = (root / "set").string();

  const CliResult unknown = run_cli({"trial", "--from", folder, "--run", "env1__FP-AW__obstacle__t9"});
  INFO(describe(unknown));
  CHECK(unknown.exit_code == 2);
  CHECK(unknown.err.find("manifest.json: field '--run': no run 'env1__FP-AW__obstacle__t9' in this folder (6 "
                         "runs, e.g. ") != std::string::npos);
  CHECK(unknown.err.find("env1__FP-AW__obstacle__t0") != std::string::npos);

  const CliResult missing = run_cli({"trial", "--from", (root / "nowhere").string(), "--run", kRun});
  INFO(describe(missing));
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find("no such folder") != std::string::npos);

  fs::create_directories(root / "empty");
  const CliResult empty = run_cli({"trial", "--from", (root / "empty").string(), "--run", kRun});
  INFO(describe(empty));
  CHECK(empty.exit_code == 2);
  CHECK(empty.err.find("missing or unreadable manifest") != std::string::npos);

  // A run listed in the manifest but without a record (a shard's or an unfinished run).
  fs::copy(root / "set", root / "unfinished", fs::copy_options::recursive);
  fs::remove(root / "unfinished/runs" / (kRun + ".json"));
  const CliResult unfinished = run_cli({"trial", "--from", (root / "unfinished").string(), "--run", kRun});
  INFO(describe(unfinished));
  CHECK(unfinished.exit_code == 2);
  CHECK(unfinished.err.find("has no record yet") != std::string::npos);

  // An edited manifest fails its checksum; edited with a new checksum, its config no longer
  // matches its digest: replaying it would check the wrong thing.
  fs::copy(root / "set", root / "edited", fs::copy_options::recursive);
  nlohmann::json manifest = nlohmann::json::parse(slurp(root / "edited/manifest.json"));
  manifest["config"]["experiment"]["steps"] = 21;
  write_text(root / "edited/manifest.json", manifest.dump(1) + "\n");
  const CliResult edited = run_cli({"trial", "--from", (root / "edited").string(), "--run", kRun});
  INFO(describe(edited));
  CHECK(edited.exit_code == 2);
  CHECK(edited.err.find("manifest.json: field 'checksum': the manifest does not match its checksum") != std::string::npos);
  write_text(root / "edited/manifest.json", formbench::with_checksum(manifest).dump(1) + "\n");
  const CliResult resealed = run_cli({"trial", "--from", (root / "edited").string(), "--run", kRun});
  INFO(describe(resealed));
  CHECK(resealed.exit_code == 2);
  CHECK(resealed.err.find("does not match config_digest") != std::string::npos);

  // --from replaces the trial's own inputs; --run needs it.
  CHECK(run_cli({"trial", "--from", folder, "--run", kRun, "--steps", "5"}).exit_code == 2);
  CHECK(run_cli({"trial", "--from", folder}).exit_code == 2);
  CHECK(run_cli({"trial", "--run", kRun, "--env", "x.yaml", "--method", "y.yaml"}).exit_code == 2);
  const CliResult no_env = run_cli({"trial", "--method", "y.yaml"});
  CHECK(no_env.exit_code == 2);
  CHECK(no_env.err.find("'--env': is required") != std::string::npos);
}
