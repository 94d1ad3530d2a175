// A record made in one checkout is byte-identical in another (issue 26): the same experiment run
// in two copies of the inputs, one named by absolute paths from elsewhere (as scripts/study does)
// and one by relative paths from inside, gives the same run records, tables and claims.json, and
// no stored file holds a path of either copy.
#include <catch2/catch.hpp>

#include <filesystem>
#include <sstream>

#include "cli_process.hpp"

using namespace formbench::cli_test;
namespace fs = std::filesystem;

namespace {

/// A copy of the inputs an experiment reads: configs/ and environments/.
fs::path inputs_copy(const std::string& name) {
  const fs::path root = scratch_dir(name);
  for (const char* folder : {"configs", "environments"})
    fs::copy(source_dir() / folder, root / folder, fs::copy_options::recursive);
  return root;
}

std::string without_wall_column(const std::string& csv) {
  std::istringstream in(csv);
  std::string out;
  for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

}  // namespace

TEST_CASE("the same experiment in two checkouts writes byte-identical records and claims", "[cli][paths]") {
  const fs::path a = inputs_copy("checkout-a"), b = inputs_copy("checkout-b");
  const std::vector<std::string> small = {"--set", "steps=30", "--set", "trials=1", "--jobs", "2", "--quiet"};
  // a: everything by absolute path, from another folder, the methods set as scripts/study sets them.
  std::vector<std::string> run_a = {"run", (a / "configs/smoke.yaml").string(), "--out", (a / "results/smoke").string(),
                                    "--set", "methods=[" + (a / "configs/methods/fp-aw.yaml").string() + ", " +
                                                 (a / "configs/methods/fp.yaml").string() + ", " +
                                                 (a / "configs/methods/fs.yaml").string() + ", " +
                                                 (a / "configs/methods/af.yaml").string() + "]"};
  run_a.insert(run_a.end(), small.begin(), small.end());
  REQUIRE(run_cli(run_a, scratch_dir("elsewhere")).exit_code == 0);
  // b: relative paths, from the copy's root.
  std::vector<std::string> run_b = {"run", "configs/smoke.yaml", "--out", "results/smoke"};
  run_b.insert(run_b.end(), small.begin(), small.end());
  REQUIRE(run_cli(run_b, b).exit_code == 0);
  const CliResult claims_a = run_cli({"claims", (a / "results/smoke").string(), (a / "configs/claims/paper.yaml").string()});
  const CliResult claims_b = run_cli({"claims", "results/smoke", "configs/claims/paper.yaml"}, b);
  REQUIRE(claims_a.exit_code != -1);
  REQUIRE(claims_a.exit_code == claims_b.exit_code);

  const fs::path out_a = a / "results/smoke", out_b = b / "results/smoke";
  int records = 0;
  for (const auto& entry : fs::directory_iterator(out_a / "runs")) {
    INFO(entry.path().string());
    CHECK(slurp(entry.path()) == slurp(out_b / "runs" / entry.path().filename()));
    ++records;
  }
  CHECK(records == 6);
  for (const char* file : {"tables.csv", "tables.json", "tables.md", "claims.json"}) {
    INFO(file);
    CHECK(slurp(out_a / file) == slurp(out_b / file));
  }
  CHECK(without_wall_column(slurp(out_a / "runs.csv")) == without_wall_column(slurp(out_b / "runs.csv")));
  // The manifests differ only in the time they were written; neither names a path of its copy.
  for (const fs::path& out : {out_a, out_b})
    for (const char* file : {"manifest.json", "claims.json"}) {
      INFO(out / file);
      const std::string text = slurp(out / file);
      CHECK(text.find(a.string()) == std::string::npos);
      CHECK(text.find(b.string()) == std::string::npos);
      CHECK(text.find("\"/") == std::string::npos);  // no absolute path at all
    }
  auto without_time = [](std::string text) {
    for (const char* key : {"\"start_time\"", "\"checksum\""}) {
      const auto at = text.find(key);
      if (at != std::string::npos) text.erase(at, text.find('\n', at) - at);
    }
    return text;
  };
  CHECK(without_time(slurp(out_a / "manifest.json")) == without_time(slurp(out_b / "manifest.json")));
}
