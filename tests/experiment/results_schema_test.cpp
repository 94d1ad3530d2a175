// docs/results.md is the schema of the output files: every field of a real run's files must be
// documented there and every documented (non-optional) field must be present.
#include <catch2/catch.hpp>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "source_dir.hpp"
#include "formbench/core/atomic_file.hpp"
#include "formbench/experiment/claims.hpp"
#include "formbench/experiment/output_folder.hpp"
#include "formbench/experiment/trial_runner.hpp"

using namespace formbench;
namespace fs = std::filesystem;

namespace {

struct Documented {
  std::set<std::string> fields, optional;
};

/// Field names (first table column, in backticks) per "## <file>" section of docs/results.md.
std::map<std::string, Documented> documented_fields() {
  std::map<std::string, Documented> out;
  std::istringstream in(read_file(kSource / "docs/results.md"));
  std::string line, section;
  const std::regex row(R"(^\| `([^`]+)` \|(.*)\|$)");
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) {
      section = line.substr(3);
      section = std::regex_replace(section, std::regex("&lt;"), "<");
      section = std::regex_replace(section, std::regex("&gt;"), ">");
      continue;
    }
    std::smatch m;
    if (std::regex_match(line, m, row)) {
      out[section].fields.insert(m[1]);
      if (m[2].str().find("*optional*") != std::string::npos) out[section].optional.insert(m[1]);
    }
  }
  return out;
}

/// Dotted field paths of a JSON document; maps listed in `named` have their keys replaced by a
/// placeholder, and `opaque` fields are not descended into.
void flatten(const nlohmann::json& j, const std::string& prefix, std::set<std::string>& out,
             const std::map<std::string, std::string>& named, const std::set<std::string>& opaque) {
  if (!j.is_object() || opaque.count(prefix)) {
    out.insert(prefix);
    return;
  }
  for (const auto& [key, value] : j.items()) {
    std::string k = key;
    if (auto it = named.find(prefix); it != named.end()) k = it->second;
    flatten(value, prefix.empty() ? k : prefix + "." + k, out, named, opaque);
  }
}

void check_fields(const std::string& section, const std::set<std::string>& fields) {
  const auto docs = documented_fields();
  REQUIRE(docs.count(section));
  const Documented& d = docs.at(section);
  for (const auto& f : fields) {
    INFO(section << ": field in the output but not in docs/results.md: " << f);
    CHECK(d.fields.count(f));
  }
  for (const auto& f : d.fields) {
    if (d.optional.count(f)) continue;
    INFO(section << ": documented field missing from the output: " << f);
    CHECK(fields.count(f));
  }
}

void check_file(const std::string& section, const nlohmann::json& real,
                const std::map<std::string, std::string>& named = {},
                const std::set<std::string>& opaque = {}) {
  std::set<std::string> fields;
  flatten(real, "", fields, named, opaque);
  check_fields(section, fields);
}

std::vector<std::string> csv_header(const fs::path& file) {
  std::istringstream in(read_file(file));
  std::string line, cell;
  std::getline(in, line);
  std::vector<std::string> cells;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) cells.push_back(cell);
  return cells;
}
}  // namespace

TEST_CASE("a real run's output matches docs/results.md", "[experiment][schema]") {
  const Experiment e = load_experiment(kSource / "configs/smoke.yaml", {"steps=40", "trials=1"});
  const auto dir = fs::temp_directory_path() / ("formbench-schema-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  RunExperimentOptions o;
  o.jobs = 2;
  o.output = dir;
  const auto result = run_experiment(e, make_run_function(e), o);
  REQUIRE(result.complete);
  const std::set<std::string> opaque_manifest = {"config", "runs", "true_costs", "environments", "methods"};
  check_file("manifest.json", nlohmann::json::parse(read_file(dir / "manifest.json")), {}, opaque_manifest);
  int records = 0;
  for (const auto& entry : fs::directory_iterator(dir / "runs")) {
    const auto rec = nlohmann::json::parse(read_file(entry.path()));
    check_file("runs/<id>.json", rec, {}, {"method_summary", "final_poses"});
    const auto timing = nlohmann::json::parse(read_file(dir / "timing" / entry.path().filename()));
    check_file("timing/<id>.json", timing);
    ++records;
  }
  CHECK(records == static_cast<int>(enumerate_runs(e).size()));
  check_file("tables.json", nlohmann::json::parse(read_file(dir / "tables.json")),
             {{"tables", "<cost>"}, {"tables.<cost>.environments", "<env>"},
              {"tables.<cost>.environments.<env>", "<method>"}, {"tables.<cost>.total", "<method>"},
              {"all_total", "<method>"}, {"tables.<cost>.environments.<env>.<method>.safety", "<counter>"},
              {"tables.<cost>.total.<method>.safety", "<counter>"}, {"all_total.<method>.safety", "<counter>"}},
             {"true_costs", "environments", "methods", "safety_counters"});

  // tables.csv: the first version's columns, then the appended ones, named as documented.
  std::set<std::string> table_columns;
  for (const std::string& c : csv_header(dir / "tables.csv"))
    table_columns.insert(c.rfind("safety_", 0) == 0 ? "safety_<counter>" : c);
  check_fields("tables.csv", table_columns);
  CHECK(read_file(dir / "tables.csv").rfind("true_cost,environment,method,mean,std,relative,trials,failed,", 0) == 0);
  CHECK(table_columns.count("safety_<counter>"));  // the Robotarium counters are there

  // runs.csv: one row per run, mean_<name> and safety_<counter> columns as the records hold them.
  std::set<std::string> run_columns;
  for (const std::string& c : csv_header(dir / "runs.csv"))
    run_columns.insert(c.rfind("mean_", 0) == 0 ? "mean_<name>" : c.rfind("safety_", 0) == 0 ? "safety_<counter>" : c);
  check_fields("runs.csv", run_columns);
  const auto header = csv_header(dir / "runs.csv");
  for (const std::string& cost : e.true_costs)
    CHECK(std::find(header.begin(), header.end(), "mean_" + cost) != header.end());
  std::istringstream rows(read_file(dir / "runs.csv"));
  int lines = 0;
  for (std::string line; std::getline(rows, line);) ++lines;
  CHECK(lines == 1 + static_cast<int>(enumerate_runs(e).size()));

  // claims.json of the shipped paper claims on this folder (the smoke experiment has the paper's
  // four methods and three true costs, and env1, one of the paper's environments).
  const FolderRuns runs = read_folder_runs(dir);
  CHECK(runs.steps == 40);
  const ClaimsReport report = check_claims_on_folder(dir, kSource / "configs/claims/paper.yaml");
  const auto claims = nlohmann::json::parse(claims_to_json(report));
  std::set<std::string> claim_fields;
  const std::map<std::string, std::string> per_method = {
      {"paper_comparison.totals.table1.paper", "<method>"}, {"paper_comparison.totals.table1.ours", "<method>"},
      {"paper_comparison.totals.table2.paper", "<method>"}, {"paper_comparison.totals.table2.ours", "<method>"}};
  // The printed totals are null here (the folder has one of the paper's four environments).
  flatten(claims, "", claim_fields, per_method,
          {"claims", "paper_comparison.totals.table1.paper_printed", "paper_comparison.totals.table2.paper_printed"});
  REQUIRE(claims["claims"].size() == 6);
  for (const auto& c : claims["claims"])
    flatten(c, "claims[]", claim_fields,
            {{"claims[].totals", "<method>"}, {"claims[].environment_vote.values", "<env>"}},
            {"claims[].parameters"});
  REQUIRE(claims["paper_comparison"]["rows"].size() == 3);  // env1: P, O, V
  for (const auto& row : claims["paper_comparison"]["rows"]) flatten(row, "paper_comparison.rows[]", claim_fields, {}, {});
  check_fields("claims.json", claim_fields);
}

TEST_CASE("a folder lock matches docs/results.md", "[experiment][schema]") {
  const auto dir = fs::temp_directory_path() / ("formbench-schema-lock-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const FolderLock lock(dir, {"formbench run"});
  check_file("One writer per folder: `formbench.lock`", nlohmann::json::parse(read_file(lock.file())));
}
