#pragma once
// runs.csv: the long table of a result folder, one row per run (the start of an analysis in pandas
// or R). Columns (docs/results.md): id, environment, method, true_cost, trial, seed, status,
// reason, mean_<name> for every mean the records hold, safety_<counter> for every safety counter,
// wall_s. Column names come from the records, so a folder with other true costs gets its own.
#include <optional>
#include <string>
#include <vector>

#include "formbench/experiment/run_record.hpp"

namespace formbench {

/// One CSV field: quoted (RFC 4180: "..." with inner quotes doubled) when it holds a comma, a
/// quote, a CR or an LF, verbatim otherwise.
std::string csv_field(const std::string& text);

/// runs.csv of `runs` (in the given order). `wall_s[i]` is run i's wall time, if known (empty
/// cell otherwise). The mean columns follow `true_costs` (the table order) for the names it holds,
/// then any other mean name of the records in alphabetical order.
std::string runs_to_csv(const std::vector<std::string>& true_costs, const std::vector<RunRecord>& runs,
                        const std::vector<std::optional<double>>& wall_s);

}  // namespace formbench
