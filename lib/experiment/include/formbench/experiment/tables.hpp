#pragma once
// Relative-cost tables (the paper's Tables 1 and 2) from run outcomes.
//
//   mean(c, e, m)     = mean over the ok trials of the run's mean-over-steps true cost c
//   relative(c, e, m) = mean(c, e, m) / min_m' mean(c, e, m')   (paper, "Evaluation Metrics")
//   TOTAL(c, m)       = sum_e relative(c, e, m);   ALL(m) = sum_c TOTAL(c, m)
//   (the total and overall rows; tables.csv names them by the words TOTAL and ALL)
//
// Zero rule (relative_rule.hpp, docs/results.md): by default the means are floored at the
// measurement's resolution, one event per trial, so the best method is exactly 1 and no mean
// near 0 can blow a ratio up; the rule of formbench.tables/1 is an option. Cells whose trials
// all failed have no mean and no relative, and count in no total.
//
// Companion metric (issue 12 item 7): rank(c, e, m) = rank of mean(c, e, m) among the methods of
// the row (1 = lowest mean, ties share the average rank). It is bounded by the number of methods.
// TOTAL and ALL rows carry the rank sum and the mean rank over their ranked cells.
//
// Safety: every row also carries the mean, over the distinct ok runs that score its cells, of each
// Robotarium counter the run records hold (safety.* and obstacle_crossings).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "formbench/experiment/cost_selector.hpp"
#include "formbench/experiment/relative_rule.hpp"
#include "formbench/experiment/run_record.hpp"

namespace formbench {

/// How tables.csv writes the environment of a row summed over every environment.
inline constexpr const char* kTotalEnvironmentWord = "TOTAL";

/// A row of the tables: a cell (one true cost, one environment), a total over the environments of
/// one true cost, or the overall total (every true cost and environment) of a method.
struct TableCell {
  CostSelector true_cost;                  ///< one true cost, or every one (overall rows)
  std::optional<std::string> environment;  ///< nullopt: summed over every environment
  std::string method;
  std::optional<double> mean, std, relative;
  int trials = 0;  ///< ok trials that enter the mean
  int failed = 0;
  std::optional<double> rank;       ///< cell: rank in its row; TOTAL / ALL: sum of the cells' ranks
  std::optional<double> mean_rank;  ///< rank / number of ranked cells (a cell: its rank)
  std::map<std::string, double> safety;  ///< counter -> mean per run (counters no run holds are absent)
};

struct Tables {
  std::vector<std::string> true_costs, environments, methods;  ///< in experiment order
  std::vector<std::string> safety_counters;  ///< counter names in column order (may be empty)
  std::vector<TableCell> cells;   ///< per (true cost, environment, method), in that order
  std::vector<TableCell> totals;  ///< every environment, per (true cost, method)
  std::vector<TableCell> overall; ///< every true cost and environment, per method
  RelativeRule relative_rule;     ///< how `relative` was derived (unknown for a parsed tables.csv)
  /// cells holds every (true cost, environment, method) of the three lists, in that order, as
  /// tables_from_trials builds it: lookups by position need not check the names (the claims'
  /// bootstrap builds thousands of tables). False for parsed tables, which may lack cells.
  bool cells_in_order = false;
  /// The cell (find), the total over every environment (find_total) or the overall row
  /// (find_overall), or nullptr.
  const TableCell* find(const std::string& true_cost, const std::string& env,
                        const std::string& method) const;
  const TableCell* find_total(const std::string& true_cost, const std::string& method) const;
  const TableCell* find_overall(const std::string& method) const;
  /// The row of this table with the same true cost, environment and method as `row`.
  const TableCell* find_row(const TableCell& row) const;
  /// The cell of true_costs[ci], environments[ei], methods[mi] (positions found once by the
  /// caller: the claims' bootstrap asks for thousands of cells per resample); null when absent.
  const TableCell* find_at(std::size_t ci, std::size_t ei, std::size_t mi) const;
};

/// The words of a row's first two columns in tables.csv: the true cost or ALL, the environment
/// or TOTAL.
std::string true_cost_word(const TableCell& row);
std::string environment_word(const TableCell& row);

/// The ok trials of one cell: their means in trial order, and how many trials failed.
struct CellTrials {
  std::vector<double> values;
  std::vector<int> trial_ids;  ///< the trial index of each value
  /// The true cost of every run behind the values (RunRecord::true_cost) when they share one;
  /// nullopt for a cell mixing them or without runs. Cells of one environment and method whose
  /// runs are scored on every true cost come from the same trajectories (the bootstrap pairs them).
  std::optional<CostSelector> runs_true_cost;
  int failed = 0;
};

/// Per (true cost, environment, method), in the order of Tables::cells, the trials that score it:
/// a run observing cost c scores only c; a run of CostSelector::every() scores every cost.
std::vector<CellTrials> collect_cell_trials(const std::vector<std::string>& true_costs,
                                            const std::vector<std::string>& environments,
                                            const std::vector<std::string>& methods,
                                            const std::vector<RunRecord>& runs);

/// Tables (means, std, relative costs by `rule`, ranks and totals; no safety) from per-cell trials
/// in the order of collect_cell_trials. The claims' bootstrap calls it on resampled trials.
Tables tables_from_trials(const std::vector<std::string>& true_costs,
                          const std::vector<std::string>& environments,
                          const std::vector<std::string>& methods, const std::vector<CellTrials>& trials,
                          const RelativeRule& rule);

/// Recompute every relative cost, rank and TOTAL / ALL row of `t` from its cells' means with
/// `t.relative_rule` (the one place of the rules above; throws std::invalid_argument for a rule
/// that does not validate). Safety means of the TOTAL / ALL rows are dropped.
void derive_relative_costs(Tables& t);

/// tables_from_trials(collect_cell_trials(...)) plus the safety means.
Tables build_tables(const std::vector<std::string>& true_costs,
                    const std::vector<std::string>& environments,
                    const std::vector<std::string>& methods, const std::vector<RunRecord>& runs,
                    const RelativeRule& rule);

/// Every row of `t` in the order of tables.csv: per true cost its cells, then its TOTAL rows;
/// then the ALL rows.
std::vector<const TableCell*> table_rows(const Tables& t);

/// CSV: the header true_cost,environment,method,mean,std,relative,trials,failed (fixed since the
/// first version), then rank,mean_rank and one safety_<counter> column per safety counter.
std::string tables_to_csv(const Tables& t);
std::string tables_to_json(const Tables& t);
/// Markdown laid out like the paper (one table per true cost, then the combined Table 2), then the
/// mean ranks and the safety counters.
std::string tables_to_markdown(const Tables& t);
/// Parse tables.csv back (used by compare), with or without the appended columns; throws
/// std::runtime_error on a malformed file.
Tables tables_from_csv(const std::string& csv);
/// Parse tables.json back (formbench.tables/1 or /2): names, means, std, trial counts, relative
/// costs and ranks, and the zero rule /2 records (/1: lowest_positive, the only rule it had).
/// Throws std::runtime_error on a malformed file.
Tables tables_from_json(const nlohmann::json& j);

/// Deterministic number text for table files (9 significant digits).
std::string format_number(double v);

}  // namespace formbench
