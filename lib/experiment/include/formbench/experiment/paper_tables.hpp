#pragma once
// The paper's printed tables (configs/claims/paper_tables.yaml, the one place they live): Table 1
// (relative protection cost), Table 2 (relative cost over P, O and V, with its printed typo
// corrected as the file says) and the commented-out "Average True Cost" table of raw means.
// `formbench claims` compares a folder with them (paper_comparison.hpp); the tests feed them to
// the claims.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "formbench/core/fields.hpp"
#include "formbench/experiment/tables.hpp"

namespace formbench {

/// A map of rows by name (an environment, or a true cost's label), each a list of numbers (one
/// per method): a table's `rows` key. Which names and how many numbers is checked against the
/// file's other keys (PaperTablesFile::validate).
struct PaperRows {
  std::vector<std::pair<std::string, std::vector<double>>> rows;  ///< in file order
  const std::vector<double>* find(const std::string& name) const;
  void read_field(YamlReader& reader, const std::string& key);
  nlohmann::json write_field() const;
};

/// A map of PaperRows by environment (Table 2's rows: environment -> label -> values).
struct PaperRowGroups {
  std::vector<std::pair<std::string, PaperRows>> groups;  ///< in file order
  const PaperRows* find(const std::string& name) const;
  void read_field(YamlReader& reader, const std::string& key);
  nlohmann::json write_field() const;
};

/// configs/claims/paper_tables.yaml as written, one field list (docs/results.md).
struct PaperTablesFile {
  struct Cost {
    std::string label;               ///< P, O, V
    std::vector<std::string> names;  ///< the true costs of a folder it matches, in preference order
    void validate() const;
    template <class Archive>
    void serialize(Archive& a) {
      a.required_field("label", label);
      a.required_field("names", names);
    }
  };
  struct Table1 {
    std::string true_cost;  ///< a label of true_costs
    PaperRows rows;         ///< by environment
    std::vector<double> total_sum;
    template <class Archive>
    void serialize(Archive& a) {
      a.required_field("true_cost", true_cost);
      a.field("rows", rows);
      a.required_field("total_sum", total_sum);
    }
  };
  struct Table2 {
    PaperRowGroups rows;  ///< by environment, then label
    std::vector<double> total_sum;
    template <class Archive>
    void serialize(Archive& a) {
      a.field("rows", rows);
      a.required_field("total_sum", total_sum);
    }
  };
  struct Correction {
    std::string table, environment, true_cost, use, why;  ///< a Table 2 row replaced by Table 1's
    template <class Archive>
    void serialize(Archive& a) {
      a.required_field("table", table, {"table2"});  // only Table 2 rows are corrected ...
      a.required_field("environment", environment);
      a.required_field("true_cost", true_cost);
      a.required_field("use", use, {"table1"});      // ... from Table 1
      a.required_field("why", why);
    }
  };
  struct AverageTrueCost {
    std::vector<std::string> printed_columns;  ///< the draft table's column names
    std::vector<std::string> methods;          ///< our name of each printed column
    PaperRowGroups rows;                       ///< by environment, then label, in printed column order
    template <class Archive>
    void serialize(Archive& a) {
      a.required_field("printed_columns", printed_columns);
      a.required_field("methods", methods);
      a.field("rows", rows);
    }
  };

  std::vector<std::string> methods, environments;
  std::vector<Cost> true_costs;
  double printed_precision = 0;
  Table1 table1;
  Table2 table2;
  std::vector<Correction> corrections;           ///< optional key
  std::optional<AverageTrueCost> average_true_cost;  ///< optional key

  /// Every name a key refers to exists, every row has one number per method; throws FieldError.
  void validate() const;
  template <class Archive>
  void serialize(Archive& a) {
    a.required_field("methods", methods);
    a.required_field("environments", environments);
    a.field("true_costs", true_costs);
    a.required_field("printed_precision", printed_precision, kPositive);
    a.required_field("table1", table1);
    a.required_field("table2", table2);
    if (a.has("corrections")) a.field("corrections", corrections);
    if (a.has("average_true_cost")) {
      if (!average_true_cost) average_true_cost.emplace();
      a.field("average_true_cost", *average_true_cost);
    }
  }
};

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
