#pragma once
// A result folder's tables against the paper's printed ones (paper_tables.hpp), row by row: for
// every (environment, true cost) row of Table 2 that the folder has (Table 1's rows are its P
// rows), the paper's best method and ours, Kendall's tau-b between the paper's relative costs and
// ours over the methods, the totals side by side, and our raw means next to the commented-out
// "Average True Cost" table's.
//
//   tau-b = (concordant - discordant) / sqrt((n0 - ties in x) (n0 - ties in y)),  n0 = n (n - 1) / 2
//
// over the pairs of methods; undefined (NaN) when either row is all ties. Overall: the mean of the
// rows' tau-b, and tau-b pooled over every (row, method) cell (relative costs are comparable
// across rows, as each row's best is 1). The best method of a row agrees when both rows have one
// best and it is the same method.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "formbench/experiment/paper_tables.hpp"
#include "formbench/experiment/tables.hpp"

namespace formbench {

struct PaperRow {
  std::string environment, label, true_cost;  ///< true_cost: the folder's cost for the label
  bool table1 = false;                        ///< a row of Table 1 too
  std::vector<double> paper;                  ///< relative costs, per method (the paper's order)
  std::vector<std::optional<double>> ours, our_means;
  std::vector<double> paper_raw;              ///< the draft's raw means; empty when none
  std::vector<std::string> paper_best, our_best;
  bool agree = false;
  double tau_b = 0;                           ///< NaN when undefined
};

struct PaperComparison {
  std::string paper_file;
  bool applicable = false;
  std::string reason;                          ///< why not, when not applicable
  std::vector<std::string> methods;
  std::vector<std::string> raw_printed_columns;
  std::vector<PaperRow> rows;
  std::vector<std::string> missing;            ///< the paper's rows the folder lacks ("env3 O")
  int agreeing = 0, table1_rows = 0, table1_agreeing = 0;
  double mean_tau_b = 0, pooled_tau_b = 0;     ///< NaN when undefined
  int tau_rows = 0;                            ///< rows whose tau-b is defined
  /// Per method, summed over the rows compared: Table 1 (P rows) and Table 2 (every row).
  std::vector<double> paper_table1, our_table1, paper_table2, our_table2;
  /// The paper's printed Total Sum rows, when every row of the paper is compared (else empty).
  std::vector<double> printed_table1, printed_table2;
  /// "best method agrees in 4 of 12 rows (Table 1: 4 of 4); ..."
  std::string summary() const;
};

/// Kendall's tau-b of two equally long lists (NaN when undefined).
double kendall_tau_b(const std::vector<double>& x, const std::vector<double>& y);

/// Compare `ours` with `paper`. Not applicable (with the reason) when the folder lacks one of the
/// paper's methods or has none of its rows.
PaperComparison compare_with_paper(const PaperTables& paper, const Tables& ours);

nlohmann::json to_json(const PaperComparison& c);
/// The section `formbench claims` prints.
std::string to_text(const PaperComparison& c);

}  // namespace formbench
