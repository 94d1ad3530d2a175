#pragma once
// `formbench report DIR`: one self-contained HTML page of a result folder (docs/results.md,
// "report.html"): the paper's claims first (verdict, value, intervals, the readings they ran
// under, the paper's own value), Tables 1 and 2 beside the paper's printed values with each row's
// best marked and the safety counters, the spread over trials, the folder's figures and FP-AW's
// weights over time, and the provenance. With a baseline, every cell `formbench compare` finds
// moved is marked. The page loads nothing (inline CSS, SVG and data: images; a small script only
// sorts tables) and reads in full without JavaScript.
//
// Reading and rendering are apart: read_report_input gathers everything through the experiment
// library's readers (read_folder_runs, check_claims_on_folder, compare_cells) and throws on bad
// input before anything is written; report_to_html only formats.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "formbench/experiment/manifest.hpp"
#include "formbench/experiment/claims.hpp"
#include "formbench/experiment/compare.hpp"
#include "formbench/experiment/output_folder.hpp"
#include "formbench/experiment/paper_tables.hpp"
#include "formbench/report/readings.hpp"
#include "formbench/report/trace_weights.hpp"

namespace formbench {

struct ReportOptions {
  std::filesystem::path folder;                   ///< a complete result folder (manifest and every record)
  std::filesystem::path claims_file;              ///< the claims checked (configs/claims/paper.yaml)
  std::optional<std::filesystem::path> baseline;  ///< a folder or tables.csv, as `formbench compare` takes
  double tolerance = 0.05;                        ///< compare's tolerance
};

struct ReportFigure {
  std::string name;      ///< its path in the folder ("figures/tables.png")
  std::string data_uri;  ///< the PNG inlined
};

struct ReportTrace {
  std::string run_id, method;
  std::vector<std::string> basis;  ///< the method's basis names, in the order of w0, w1, ...
  WeightTrace trace;
};

struct ReportInput {
  ReportOptions options;
  Manifest manifest;
  FolderRuns runs;
  Tables tables;                       ///< rebuilt from the records with the default zero rule (= tables.csv)
  std::vector<CellTrials> trials;      ///< per cell of `tables`, in its order
  Readings readings;
  ClaimsReport claims;
  std::optional<PaperTables> paper;    ///< the paper's tables the claims file names
  /// Per claim, its value on the paper's own tables, when the folder is the paper's experiment
  /// (its environments, methods and P, O, V rows); else every entry is empty and the reason says why.
  std::vector<std::optional<double>> paper_claim_values;
  std::string paper_claim_reason;
  std::optional<TablesComparison> baseline;
  std::vector<ReportFigure> figures;   ///< FOLDER/figures/*.png, by name
  std::vector<ReportTrace> traces;     ///< FOLDER/traces/<run id>.csv with weights, by name
  std::vector<std::string> notes;      ///< things the reader should know (a stale tables.csv, a trace skipped)
  std::string generator;               ///< "formbench VERSION (commit C, code digest D)"
};

/// Read everything the page shows. Throws InputError (a missing or damaged folder, record, figure
/// or trace; a bad claims file or baseline) or ReadError (a file that cannot be read). It takes no
/// lock: the command does, when it writes into the folder.
ReportInput read_report_input(const ReportOptions& options);

/// The page: deterministic for its input (no clock), so a rerun writes the same bytes.
std::string report_to_html(const ReportInput& input);

}  // namespace formbench
