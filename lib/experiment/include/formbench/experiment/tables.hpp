#pragma once
// Relative-cost tables (the paper's Tables 1 and 2) from run outcomes.
//
//   mean(c, e, m)     = mean over the ok trials of the run's mean-over-steps true cost c
//   relative(c, e, m) = mean(c, e, m) / min_m' mean(c, e, m')   (paper, "Evaluation Metrics")
//   TOTAL(c, m)       = sum_e relative(c, e, m);   ALL(m) = sum_c TOTAL(c, m)
//
// Zero rule (docs/results.md): the denominator is the lowest *positive* mean; a method whose mean
// is 0 gets relative 0; when every mean is 0 all relatives are 1. Cells whose trials all failed
// have no mean and no relative, and count in no total.
#include <optional>
#include <string>
#include <vector>

#include "formbench/experiment/run_record.hpp"

namespace formbench {

struct TableCell {
  std::string true_cost, environment, method;
  std::optional<double> mean, std, relative;
  int trials = 0;  ///< ok trials that enter the mean
  int failed = 0;
};

struct Tables {
  std::vector<std::string> true_costs, environments, methods;  ///< in experiment order
  std::vector<TableCell> cells;   ///< per (true cost, environment, method), in that order
  std::vector<TableCell> totals;  ///< environment "TOTAL", per (true cost, method)
  std::vector<TableCell> overall; ///< true cost "ALL", environment "TOTAL", per method
  const TableCell* find(const std::string& true_cost, const std::string& env,
                        const std::string& method) const;
};

/// Which runs score which cells: a run observing cost c scores only c; an "all" run scores every cost.
Tables build_tables(const std::vector<std::string>& true_costs,
                    const std::vector<std::string>& environments,
                    const std::vector<std::string>& methods, const std::vector<RunOutcome>& runs);

/// CSV with the fixed header true_cost,environment,method,mean,std,relative,trials,failed.
std::string tables_to_csv(const Tables& t);
std::string tables_to_json(const Tables& t);
/// Markdown laid out like the paper (one table per true cost, then the combined Table 2).
std::string tables_to_markdown(const Tables& t);
/// Parse tables.csv back (used by compare); throws std::runtime_error on a malformed file.
Tables tables_from_csv(const std::string& csv);

/// Deterministic number text for table files (9 significant digits).
std::string format_number(double v);

}  // namespace formbench
