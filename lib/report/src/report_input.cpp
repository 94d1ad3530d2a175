#include <algorithm>
#include <map>

#include "formbench/core/atomic_file.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/core/join.hpp"
#include "formbench/report/html.hpp"
#include "formbench/report/report.hpp"

namespace formbench {
namespace {

namespace fs = std::filesystem;

/// The files of `folder/sub` whose name ends in `extension`, by name; none when it is no folder.
std::vector<fs::path> files_in(const fs::path& folder, const std::string& sub, const std::string& extension) {
  std::vector<fs::path> out;
  std::error_code ec;
  if (!fs::is_directory(folder / sub, ec)) return out;
  for (const fs::directory_entry& e : fs::directory_iterator(folder / sub, ec))
    if (e.path().extension() == extension && e.is_regular_file(ec)) out.push_back(e.path());
  if (ec) throw InputError({(folder / sub).string()}, "", "cannot list the folder: " + ec.message());
  std::sort(out.begin(), out.end());
  return out;
}

/// Why the paper's own claim values do not apply to this folder ("" when they do).
std::string paper_mismatch(const ClaimsReport& claims, const Tables& tables, const PaperTables* paper) {
  if (!claims.paper || !paper) return "the claims file names no paper_tables";
  const PaperComparison& c = *claims.paper;
  if (!c.applicable) return c.reason;
  if (!c.missing.empty()) return "the folder lacks the paper's rows " + join(c.missing);
  if (tables.true_costs.size() != paper->true_costs.size())
    return "the folder tabulates " + std::to_string(tables.true_costs.size()) + " true costs, the paper " +
           std::to_string(paper->true_costs.size()) + " (P, O, V): its Table 2 totals are over other costs";
  if (tables.environments.size() != paper->environments.size())
    return "the folder has " + std::to_string(tables.environments.size()) + " environments, the paper " +
           std::to_string(paper->environments.size());
  return "";
}

/// Each claim's value on the paper's own (corrected) tables, its names mapped to the paper's:
/// a folder's true cost to the paper's name of the same label (P, O, V).
std::vector<std::optional<double>> paper_values(const ClaimsReport& claims, const PaperTables& paper) {
  const Tables printed = paper_relative_tables(paper);
  std::map<std::string, std::string> cost_name;  // folder's true cost -> the paper tables' name
  for (const PaperRow& row : claims.paper->rows)
    for (const PaperTables::Cost& cost : paper.true_costs)
      if (cost.label == row.label) cost_name[row.true_cost] = cost.names.front();
  std::vector<std::optional<double>> out;
  for (const ClaimResult& r : claims.results) {
    ClaimParameters p = r.claim.parameters;
    if (!p.true_cost.is_every()) {
      auto it = cost_name.find(p.true_cost.name());
      if (it == cost_name.end()) {
        out.emplace_back();
        continue;
      }
      p.true_cost = CostSelector::one(it->second);
    }
    const bool known = std::all_of(p.environments.begin(), p.environments.end(), [&](const std::string& e) {
      return std::find(paper.environments.begin(), paper.environments.end(), e) != paper.environments.end();
    });
    out.push_back(known ? std::optional<double>(r.claim.kind->value(printed, p)) : std::nullopt);
  }
  return out;
}

/// The basis names of `method` in the manifest's resolved config (w0, w1, ... when it has none).
std::vector<std::string> basis_of(const Manifest& manifest, const std::string& method, std::size_t weights) {
  std::vector<std::string> names;
  // readings_of has checked that config.methods[].config are objects.
  for (const nlohmann::json& m : manifest.config.at("methods")) {
    const nlohmann::json& c = m.at("config");
    const nlohmann::json::json_pointer basis("/planner/basis");
    if (c.value("name", "") != method || !c.contains(basis) || !c.at(basis).is_array()) continue;
    for (const nlohmann::json& b : c.at(basis)) names.push_back(b.is_object() ? b.value("name", "") : "");
  }
  if (names.size() != weights) {
    names.clear();
    for (std::size_t k = 0; k < weights; ++k) names.push_back("w" + std::to_string(k));
  }
  return names;
}

}  // namespace

ReportInput read_report_input(const ReportOptions& options) {
  std::error_code ec;
  if (!fs::is_directory(options.folder, ec))
    throw InputError({options.folder.string()}, "DIR", fs::exists(options.folder, ec) ? "is not a folder" : "no such folder");
  ReportInput in;
  in.options = options;
  // The folder through the experiment library's readers: the manifest, every finished record
  // (checksums checked), the tables as `formbench tables` builds them, and the claims.
  in.manifest = read_manifest(options.folder);
  in.runs = read_folder_runs(options.folder);
  in.tables = build_tables(in.runs);
  in.trials = collect_cell_trials(in.runs.true_costs, in.runs.environments, in.runs.methods, in.runs.runs);
  in.readings = readings_of(in.manifest.config, (options.folder / "manifest.json").string());
  in.claims = check_claims_on_folder(options.folder, options.claims_file);
  if (in.claims.paper) in.paper = load_paper_tables(in.claims.paper->paper_file);
  in.paper_claim_reason = paper_mismatch(in.claims, in.tables, in.paper ? &*in.paper : nullptr);
  in.paper_claim_values = in.paper_claim_reason.empty() ? paper_values(in.claims, *in.paper)
                                                        : std::vector<std::optional<double>>(in.claims.results.size());

  // tables.csv is what `formbench compare` reads: say so when it is not the records' tables.
  const std::optional<std::string> csv = read_file_if_exists(options.folder / "tables.csv");
  if (!csv)
    in.notes.push_back("The folder has no tables.csv; `formbench tables " + options.folder.string() + "` writes it.");
  else if (*csv != tables_to_csv(in.tables))
    in.notes.push_back("tables.csv differs from the tables rebuilt from the run records (an older formbench wrote it, "
                       "or it was edited): this page shows the rebuilt tables; `formbench tables " +
                       options.folder.string() + "` rewrites the file.");
  if (options.baseline) {
    if (!(options.tolerance >= 0)) throw InputError({}, "--tolerance", "must be >= 0");
    in.baseline = compare_cells(read_compared_tables(options.folder), read_compared_tables(*options.baseline), options.tolerance);
  }

  for (const fs::path& png : files_in(options.folder, "figures", ".png"))
    in.figures.push_back({fs::relative(png, options.folder).generic_string(), png_data_uri(read_file(png), png)});

  std::map<std::string, const RunRecord*> run_of;
  for (const RunRecord& r : in.runs.runs) run_of[r.id] = &r;
  for (const fs::path& csv_file : files_in(options.folder, "traces", ".csv")) {
    const std::string id = csv_file.stem().string();
    auto it = run_of.find(id);
    if (it == run_of.end()) {
      in.notes.push_back("traces/" + csv_file.filename().string() + " is not named after a run of this folder: not drawn.");
      continue;
    }
    WeightTrace trace = weights_from_trace_csv(read_file(csv_file), csv_file.string());
    if (trace.weights.empty()) continue;  // a method without weights (FS, AF)
    const std::string& method = it->second->method;
    in.traces.push_back({id, method, basis_of(in.manifest, method, trace.weights.size()), std::move(trace)});
  }
  in.generator = "formbench " + formbench_version() + " (commit " + formbench_git_commit() + ", code digest " +
                 (formbench_code_digest().empty() ? std::string("unknown") : formbench_code_digest()) + ")";
  return in;
}

}  // namespace formbench
