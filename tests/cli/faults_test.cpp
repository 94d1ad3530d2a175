// Faults inside a run (tests/cli/faults/): four methods fail on purpose (a NaN from a basis
// function, a failing Ipopt weight fit, an infeasible certificate QP with fail_on_infeasible, an
// exception); each of their runs must be recorded `failed` with its reason, every other run must
// finish `ok`, tables.csv must count the failures, and the exit code must be 1.
#include <algorithm>
#include <catch2/catch.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_process.hpp"

using namespace formbench::cli_test;
namespace fs = std::filesystem;

namespace {

/// Method name -> the reason its runs must fail with ("" = must finish ok).
const std::map<std::string, std::string> kExpectedReason = {
    {"FP-AW-nan", "basis function 'proximity' returned a non-finite value at step 40"},
    {"FP-AW-ipopt", "weight fit failed: solver_failed"},
    {"FS-infeasible", "barrier certificate QP infeasible at step 30"},
    {"AF-throw", "fault injection: exception thrown at step 50"},
    {"FP-AW", ""}, {"FP", ""}, {"FS", ""}, {"AF", ""}};

const std::vector<std::string> kTrueCosts = {"protection", "obstacle"};
constexpr int kTrials = 2;

struct CsvRow {
  std::string true_cost, environment, method;
  int trials = -1, failed = -1;
};

std::vector<CsvRow> read_tables_csv(const fs::path& file) {
  std::istringstream in(slurp(file));
  std::string line;
  std::getline(in, line);
  // The first version's 8 columns come first; later ones (ranks, safety) are appended.
  REQUIRE(line.rfind("true_cost,environment,method,mean,std,relative,trials,failed,", 0) == 0);
  const auto columns = static_cast<std::size_t>(std::count(line.begin(), line.end(), ',') + 1);
  std::vector<CsvRow> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::istringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    if (!line.empty() && line.back() == ',') f.push_back("");
    REQUIRE(f.size() == columns);
    rows.push_back({f[0], f[1], f[2], std::stoi(f[6]), std::stoi(f[7])});
  }
  return rows;
}

std::vector<std::string> faults_run(const fs::path& out) {
  return {"run", (source_dir() / "tests/cli/faults/faults.yaml").string(), "-j", "2", "-q",
          "--set", "steps=100", "--set", "trials=" + std::to_string(kTrials),
          "--set", "output=" + out.string()};
}

}  // namespace

TEST_CASE("injected faults fail their runs with the reason and the rest finish ok", "[cli][faults]") {
  const fs::path out = scratch_dir("faults") / "out";
  const CliResult r = run_cli(faults_run(out));
  INFO(describe(r));
  REQUIRE(r.signal == 0);
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("run(s) failed; their reasons are in runs/<id>.json (exit code 1)") != std::string::npos);

  // Every run record: failed with the injected reason, or ok with finite means.
  std::map<std::string, int> failed_per_method, ok_per_method;
  int records = 0;
  for (const auto& e : fs::directory_iterator(out / "runs")) {
    const auto rec = nlohmann::json::parse(slurp(e.path()));
    const std::string method = rec.at("method");
    INFO(e.path().filename().string() << ": " << rec.dump());
    REQUIRE(kExpectedReason.count(method) == 1);
    const std::string& reason = kExpectedReason.at(method);
    ++records;
    if (reason.empty()) {
      CHECK(rec.at("status") == "ok");
      CHECK(rec.at("means").at("protection").is_number());
      ++ok_per_method[method];
    } else {
      CHECK(rec.at("status") == "failed");
      CHECK(rec.at("reason").get<std::string>().find(reason) != std::string::npos);
      CHECK_FALSE(rec.contains("means"));
      ++failed_per_method[method];
    }
  }
  // FP-AW and its variants observe the true cost: one run per true cost and trial.
  auto runs_of = [](const std::string& m) {
    return (m.rfind("FP-AW", 0) == 0 ? static_cast<int>(kTrueCosts.size()) : 1) * kTrials;
  };
  int expected_records = 0;
  for (const auto& [method, reason] : kExpectedReason) {
    INFO(method);
    expected_records += runs_of(method);
    CHECK((reason.empty() ? ok_per_method[method] : failed_per_method[method]) == runs_of(method));
  }
  CHECK(records == expected_records);

  // tables.csv: a faulty method's cells have no trials and count both failures.
  const auto rows = read_tables_csv(out / "tables.csv");
  int cells = 0;
  for (const auto& row : rows) {
    INFO(row.true_cost << "," << row.environment << "," << row.method);
    REQUIRE(kExpectedReason.count(row.method) == 1);
    const bool faulty = !kExpectedReason.at(row.method).empty();
    const int per_cell = row.true_cost == "ALL" ? static_cast<int>(kTrueCosts.size()) * kTrials : kTrials;
    CHECK(row.failed == (faulty ? per_cell : 0));
    CHECK(row.trials == (faulty ? 0 : per_cell));
    ++cells;
  }
  // (2 true costs x (env1 + TOTAL) + ALL) x 8 methods
  CHECK(cells == (static_cast<int>(kTrueCosts.size()) * 2 + 1) * 8);

  // A rerun resumes: failed runs are deterministic results, kept, not redone; same exit code.
  const auto tables = slurp(out / "tables.csv");
  const CliResult again = run_cli(faults_run(out));
  INFO(describe(again));
  CHECK(again.exit_code == 1);
  CHECK(again.err.find(" 0 run(s) done, " + std::to_string(expected_records) + " already finished") !=
        std::string::npos);
  CHECK(slurp(out / "tables.csv") == tables);
}

TEST_CASE("formbench trial reports an injected fault as status failed and exit 1", "[cli][faults]") {
  const CliResult r = run_cli({"trial", "--env", (source_dir() / "environments/env1.yaml").string(),
                               "--method", (source_dir() / "tests/cli/faults/af-throw.yaml").string(),
                               "--steps", "100"});
  INFO(describe(r));
  CHECK(r.exit_code == 1);
  const auto summary = nlohmann::json::parse(r.out);
  CHECK(summary.at("status") == "failed");
  CHECK(summary.at("reason") == "fault injection: exception thrown at step 50");
}

TEST_CASE("two jobs solving Ipopt weight fits at once finish ok", "[cli][faults]") {
  // Debian's Ipopt uses sequential MUMPS, which is not thread-safe: without the process-wide
  // lock in solve_qp_ipopt two workers crash the process (SIGSEGV in dmumps, or MUMPS'
  // "MPI_ABORT" that exits 0 with no results, or a Fortran runtime error that exits 2).
  const fs::path out = scratch_dir("concurrent-ipopt") / "out";
  const CliResult r = run_cli({"run", (source_dir() / "tests/cli/faults/concurrent_ipopt.yaml").string(),
                               "-j", "2", "-q", "--out", out.string()});
  INFO(describe(r));
  CHECK(r.signal == 0);
  CHECK(r.exit_code == 0);
  CHECK(finished_records(out) == 4);
  CHECK(fs::is_regular_file(out / "tables.csv"));
}
