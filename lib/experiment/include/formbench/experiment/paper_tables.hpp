#pragma once
// The paper's printed tables (configs/claims/paper_tables.yaml, the one place they live): Table 1
// (relative protection cost), Table 2 (relative cost over P, O and V, with its printed typo
// corrected as the file says) and the commented-out "Average True Cost" table of raw means.
// `formbench claims` compares a folder with them (paper_comparison.hpp); the tests feed them to
// the claims.
#include <filesystem>
#include <string>
#include <vector>

#include "formbench/experiment/tables.hpp"

namespace formbench {

struct PaperTables {
  struct Cost {
    std::string label;               ///< P, O, V
    std::vector<std::string> names;  ///< the true costs of a folder it matches, in preference order
  };
  struct Correction {
    std::string environment, true_cost, why;  ///< a Table 2 row replaced by Table 1's
  };
  std::string file;
  std::vector<std::string> methods;       ///< column order of every row
  std::vector<std::string> environments;  ///< our names of the paper's environments
  std::vector<Cost> true_costs;           ///< Table 2's rows per environment
  std::size_t table1_cost = 0;            ///< index in true_costs of Table 1's cost (P)
  double printed_precision = 0.01;

  std::vector<std::vector<double>> table1;                   ///< [environment][method], as printed
  std::vector<std::vector<std::vector<double>>> table2;      ///< [environment][cost][method], as printed
  std::vector<std::vector<std::vector<double>>> relative;    ///< table2 after the corrections
  std::vector<double> table1_total, table2_total;            ///< the printed Total Sum rows
  std::vector<Correction> corrections;
  std::vector<std::string> raw_printed_columns;              ///< the draft table's column names
  std::vector<std::vector<std::vector<double>>> raw;         ///< [environment][cost][method]; empty: none
};

/// Read the file strictly; throws InputError naming the file, line and field.
PaperTables load_paper_tables(const std::filesystem::path& file);

/// The corrected relative costs as tables: one trial per cell whose mean is the printed value
/// (each row's best is 1.00, so the relative costs come out as printed), true costs named by each
/// label's first name, and the zero rule's floor at the printed precision.
Tables paper_relative_tables(const PaperTables& paper);

}  // namespace formbench
