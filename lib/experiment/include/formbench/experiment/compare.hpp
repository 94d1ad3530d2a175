#pragma once
// Regression check between two table sets: every relative cost and total of CURRENT is compared
// with BASELINE. A cell "moved" when |current - baseline| > tolerance * max(1, |baseline|), when it
// exists in one and not the other, or when its failed count changed.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "formbench/experiment/tables.hpp"

namespace formbench {

/// One row of tables.csv (a cell, a TOTAL or an ALL row) present in either table set, compared.
struct CellComparison {
  std::string true_cost, environment, method;  ///< as tables.csv writes them (true_cost_word, ...)
  bool in_current = false, in_baseline = false;
  std::optional<double> current_relative, baseline_relative;  ///< absent: no such row, or n/a
  int current_failed = 0, baseline_failed = 0;
  /// What moved, readable: "relative 1.20 -> 1.35 (+12.5%)", "missing in current", ...; empty
  /// when the row is within the tolerance.
  std::vector<std::string> moves;
};

struct TablesComparison {
  double tolerance = 0;
  /// Baseline's rows in the order of its tables.csv, then the rows only CURRENT has.
  std::vector<CellComparison> cells;
};

TablesComparison compare_cells(const Tables& current, const Tables& baseline, double tolerance);

/// What `formbench compare` (and `formbench report --baseline`) compares: FOLDER/tables.csv, or
/// the file itself. Throws InputError (no tables.csv there, a malformed file) or ReadError.
Tables read_compared_tables(const std::filesystem::path& folder_or_file);

struct CellDrift {
  std::string true_cost, environment, method;
  std::string what;  ///< one of CellComparison::moves
};

/// Every move of compare_cells, one entry each, in its order.
std::vector<CellDrift> compare_tables(const Tables& current, const Tables& baseline, double tolerance);

}  // namespace formbench
