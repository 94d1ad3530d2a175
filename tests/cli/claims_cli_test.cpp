// `formbench claims RESULT_DIR [CLAIMS_FILE]` through the real binary: exit 0 when every required
// claim holds, 1 when a required one fails, 2 (nothing written) for a bad folder or claims file;
// claims.json written whole; the shipped configs/claims/paper.yaml as the default.
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_process.hpp"

using namespace formbench::cli_test;
namespace fs = std::filesystem;

namespace {

/// A small complete folder of the smoke experiment (the paper's four methods and true costs).
fs::path smoke_folder(const fs::path& root) {
  const fs::path out = root / "smoke";
  const CliResult r = run_cli({"run", (source_dir() / "configs/smoke.yaml").string(), "-q", "-j", "2", "--set",
                               "steps=30", "--out", out.string()});
  INFO(describe(r));
  REQUIRE(r.exit_code == 0);
  return out;
}

fs::path claims_file(const fs::path& root, const std::string& name, const std::string& threshold,
                     const std::string& method = "FS", bool required = true) {
  const fs::path f = root / name;
  std::ofstream(f) << "bootstrap: {resamples: 200, seed: 5}\n"
                      "claims:\n"
                      "  - id: fs-vs-af\n"
                      "    text: \"FS's protection total is at most THRESHOLD times AF's\"\n"
                      "    kind: ratio\n"
                      "    parameters: {true_cost: protection, method: "
                   << method << ", reference: AF}\n    threshold: " << threshold
                   << "\n    holds_if: at_most\n    required: " << (required ? "true" : "false") << "\n";
  return f;
}

}  // namespace

TEST_CASE("claims: exit codes, claims.json and the default claims file", "[cli][claims]") {
  const fs::path root = scratch_dir("claims");
  const fs::path folder = smoke_folder(root);
  CHECK(fs::is_regular_file(folder / "runs.csv"));

  SECTION("a required claim that holds exits 0, one that fails exits 1") {
    const CliResult holds = run_cli({"claims", folder.string(), claims_file(root, "holds.yaml", "1000").string()});
    INFO(describe(holds));
    CHECK(holds.exit_code == 0);
    CHECK(holds.out.find("fs-vs-af") != std::string::npos);
    CHECK(holds.out.find("required claims holding: 1 of 1") != std::string::npos);
    const auto j = nlohmann::json::parse(slurp(folder / "claims.json"));
    CHECK(j["schema"] == "formbench.claims/2.1");
    CHECK(j["claims"][0]["verdict"] == "holds");
    CHECK(j["required_hold"] == true);

    const CliResult fails = run_cli({"claims", folder.string(), claims_file(root, "fails.yaml", "0.001").string()});
    INFO(describe(fails));
    CHECK(fails.exit_code == 1);
    CHECK(nlohmann::json::parse(slurp(folder / "claims.json"))["claims"][0]["verdict"] == "fails");
    // The same failing claim, not required: exit 0, verdict still "fails".
    const CliResult optional =
        run_cli({"claims", folder.string(), claims_file(root, "optional.yaml", "0.001", "FS", false).string()});
    INFO(describe(optional));
    CHECK(optional.exit_code == 0);
    CHECK(nlohmann::json::parse(slurp(folder / "claims.json"))["claims"][0]["verdict"] == "fails");
    // Deterministic: the same command writes the same file.
    const std::string first = slurp(folder / "claims.json");
    run_cli({"claims", folder.string(), claims_file(root, "optional.yaml", "0.001", "FS", false).string()});
    CHECK(slurp(folder / "claims.json") == first);
  }
  SECTION("without a claims file the shipped paper claims are checked") {
    const CliResult r = run_cli({"claims", folder.string()});
    INFO(describe(r));
    CHECK((r.exit_code == 0 || r.exit_code == 1));
    CHECK(r.out.find("configs/claims/paper.yaml") != std::string::npos);
    const auto j = nlohmann::json::parse(slurp(folder / "claims.json"));
    CHECK(j["claims"].size() == 6);  // (a) and (b) as direction and magnitude, (c), (d)
    CHECK((r.exit_code == 0) == j["required_hold"].get<bool>());
    // The smoke folder's env1 is the paper's Env 1: its three rows are compared with the paper's.
    CHECK(j["paper_comparison"]["rows_compared"] == 3);
    CHECK(r.out.find("paper against ours, row by row") != std::string::npos);
    CHECK(r.out.find("best method agrees in ") != std::string::npos);
    CHECK(r.out.find("% environments") != std::string::npos);
  }
  SECTION("bad input exits 2, names the file, line and field, and writes nothing") {
    const CliResult missing = run_cli({"claims", (root / "nowhere").string()});
    CHECK(missing.exit_code == 2);
    CHECK(missing.err.find("nowhere") != std::string::npos);
    const CliResult unknown =
        run_cli({"claims", folder.string(), claims_file(root, "unknown.yaml", "1", "Nimbus-7").string()});
    INFO(describe(unknown));
    CHECK(unknown.exit_code == 2);
    CHECK(unknown.err.find("unknown.yaml:6") != std::string::npos);
    CHECK(unknown.err.find("parameters.method") != std::string::npos);
    CHECK(unknown.err.find("'Nimbus-7' is not a method") != std::string::npos);
    const fs::path broken = root / "broken.yaml";
    std::ofstream(broken) << "claims: [ {id: x\n";
    const CliResult malformed = run_cli({"claims", folder.string(), broken.string()});
    CHECK(malformed.exit_code == 2);
    CHECK(malformed.err.find("broken.yaml") != std::string::npos);
    const CliResult no_file = run_cli({"claims", folder.string(), (root / "absent.yaml").string()});
    CHECK(no_file.exit_code == 2);
    CHECK(no_file.err.find("absent.yaml") != std::string::npos);
    // An incomplete folder: its tables would be wrong, so nothing is checked.
    fs::remove(folder / "runs" / "env1__FS__all__t0.json");
    const CliResult incomplete = run_cli({"claims", folder.string(), claims_file(root, "holds.yaml", "1000").string()});
    CHECK(incomplete.exit_code == 2);
    CHECK(incomplete.err.find("no finished record") != std::string::npos);
    CHECK_FALSE(fs::exists(folder / "claims.json"));
  }
}
