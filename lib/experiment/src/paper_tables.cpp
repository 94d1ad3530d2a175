#include "formbench/experiment/paper_tables.hpp"

#include <algorithm>

#include "formbench/core/join.hpp"
#include "formbench/core/yaml_reader.hpp"

namespace formbench {
namespace {

bool listed(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::size_t index_of(const std::vector<std::string>& names, const std::string& name) {
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

/// `name` at `key` is one of `names` (the file's `what`).
void check_listed(const std::string& key, const std::vector<std::string>& names, const std::string& name,
                  const std::string& what) {
  if (!listed(names, name)) throw FieldError(key, "'" + name + "' is not one of the " + what + " (" + join(names) + ")");
}

/// `rows` (at `key`) has a row of `size` numbers for each of `names`, and no other.
void check_rows(const std::string& key, const PaperRows& rows, const std::vector<std::string>& names,
                const std::string& what, std::size_t size) {
  for (const auto& [name, values] : rows.rows) {
    check_listed(key + "." + name, names, name, what);
    if (values.size() != size)
      throw FieldError(key + "." + name, "expected " + std::to_string(size) + " numbers (one per method), got " +
                                             std::to_string(values.size()));
  }
  for (const std::string& name : names)
    if (!rows.find(name)) throw FieldError(key, "has no row " + name + " (one per " + what.substr(0, what.size() - 1) + ")");
}

void check_groups(const std::string& key, const PaperRowGroups& rows, const PaperTablesFile& f,
                  const std::vector<std::string>& labels) {
  for (const auto& [environment, group] : rows.groups) {
    check_listed(key + "." + environment, f.environments, environment, "environments");
    check_rows(key + "." + environment, group, labels, "true_costs labels", f.methods.size());
  }
  for (const std::string& e : f.environments)
    if (!rows.find(e)) throw FieldError(key, "has no row " + e + " (one per environment)");
}

std::vector<std::string> labels_of(const PaperTablesFile& f) {
  std::vector<std::string> labels;
  for (const PaperTablesFile::Cost& c : f.true_costs) labels.push_back(c.label);
  return labels;
}

/// The values of `groups` as [environment][label][column], in the file's lists' order.
std::vector<std::vector<std::vector<double>>> grouped(const PaperRowGroups& groups, const PaperTablesFile& f) {
  std::vector<std::vector<std::vector<double>>> out;
  for (const std::string& e : f.environments) {
    std::vector<std::vector<double>> costs;
    for (const PaperTablesFile::Cost& c : f.true_costs) costs.push_back(*groups.find(e)->find(c.label));
    out.push_back(std::move(costs));
  }
  return out;
}

// The value stored under `name` in a list of (name, value) pairs kept in file order, or null.
template <class T>
const T* find_named(const std::vector<std::pair<std::string, T>>& named, const std::string& name) {
  for (const auto& [n, value] : named)
    if (n == name) return &value;
  return nullptr;
}

}  // namespace

const std::vector<double>* PaperRows::find(const std::string& name) const { return find_named(rows, name); }

void PaperRows::read_field(YamlReader& reader, const std::string& key) {
  YamlReader map = reader.child(key);
  rows.clear();
  for (const auto& kv : reader.raw(key))
    if (kv.first.IsScalar()) rows.emplace_back(kv.first.Scalar(), map.numbers(kv.first.Scalar()));
  map.finish();
}

nlohmann::json PaperRows::write_field() const {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, values] : rows) out[name] = values;
  return out;
}

const PaperRows* PaperRowGroups::find(const std::string& name) const { return find_named(groups, name); }

void PaperRowGroups::read_field(YamlReader& reader, const std::string& key) {
  YamlReader map = reader.child(key);
  groups.clear();
  for (const auto& kv : reader.raw(key)) {
    if (!kv.first.IsScalar()) continue;
    PaperRows rows;
    rows.read_field(map, kv.first.Scalar());
    groups.emplace_back(kv.first.Scalar(), std::move(rows));
  }
  map.finish();
}

nlohmann::json PaperRowGroups::write_field() const {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, rows] : groups) out[name] = rows.write_field();
  return out;
}

void PaperTablesFile::Cost::validate() const {
  if (names.empty()) throw FieldError("names", "needs at least one true cost name");
}

void PaperTablesFile::validate() const {
  if (methods.empty()) throw FieldError("methods", "needs at least one method");
  if (environments.empty()) throw FieldError("environments", "needs at least one environment");
  if (true_costs.empty()) throw FieldError("true_costs", "needs at least one true cost");
  const std::vector<std::string> labels = labels_of(*this);
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (std::find(labels.begin(), labels.begin() + i, labels[i]) != labels.begin() + i)
      throw FieldError("true_costs[" + std::to_string(i) + "].label", "given twice");
  const std::size_t n = methods.size();
  check_listed("table1.true_cost", labels, table1.true_cost, "true_costs labels");
  check_rows("table1.rows", table1.rows, environments, "environments", n);
  if (table1.total_sum.size() != n) throw FieldError("table1.total_sum", "expected one number per method");
  check_groups("table2.rows", table2.rows, *this, labels);
  if (table2.total_sum.size() != n) throw FieldError("table2.total_sum", "expected one number per method");
  for (std::size_t i = 0; i < corrections.size(); ++i) {
    const Correction& c = corrections[i];
    const std::string at = "corrections[" + std::to_string(i) + "].";
    check_listed(at + "environment", environments, c.environment, "environments");
    check_listed(at + "true_cost", labels, c.true_cost, "true_costs labels");
    if (c.true_cost != table1.true_cost)
      throw FieldError(at + "true_cost", "only Table 1's true cost (" + table1.true_cost + ") is in Table 1");
  }
  if (const auto& a = average_true_cost) {
    if (a->printed_columns.size() != n)
      throw FieldError("average_true_cost.printed_columns", "needs one name per method (" + std::to_string(n) + ")");
    if (a->methods.size() != n)
      throw FieldError("average_true_cost.methods", "needs one of our method names per printed column");
    for (const std::string& m : a->methods) check_listed("average_true_cost.methods", methods, m, "methods");
    check_groups("average_true_cost.rows", a->rows, *this, labels);
  }
}

PaperTables load_paper_tables(const std::filesystem::path& file) {
  YamlReader r(load_yaml_file(file), file.string());
  PaperTablesFile f;
  FieldReader::read_into(r, f);
  PaperTables p;
  p.file = file.string();
  p.methods = f.methods;
  p.environments = f.environments;
  for (const PaperTablesFile::Cost& c : f.true_costs) p.true_costs.push_back({c.label, c.names});
  const std::vector<std::string> labels = labels_of(f);
  p.table1_cost = index_of(labels, f.table1.true_cost);
  p.printed_precision = f.printed_precision;
  for (const std::string& e : p.environments) p.table1.push_back(*f.table1.rows.find(e));
  p.table1_total = f.table1.total_sum;
  p.table2 = grouped(f.table2.rows, f);
  p.table2_total = f.table2.total_sum;
  p.relative = p.table2;
  for (const PaperTablesFile::Correction& c : f.corrections) {
    p.relative[index_of(p.environments, c.environment)][index_of(labels, c.true_cost)] =
        p.table1[index_of(p.environments, c.environment)];
    p.corrections.push_back({c.environment, c.true_cost, c.why});
  }
  if (const auto& a = f.average_true_cost) {
    p.raw_printed_columns = a->printed_columns;
    const auto printed = grouped(a->rows, f);
    p.raw = printed;
    std::vector<std::size_t> column_of(p.methods.size());  // our method -> printed column
    for (std::size_t k = 0; k < a->methods.size(); ++k) column_of[index_of(p.methods, a->methods[k])] = k;
    for (std::size_t e = 0; e < printed.size(); ++e)
      for (std::size_t c = 0; c < printed[e].size(); ++c)
        for (std::size_t m = 0; m < p.methods.size(); ++m) p.raw[e][c][m] = printed[e][c][column_of[m]];
  }
  return p;
}

Tables paper_relative_tables(const PaperTables& p) {
  std::vector<std::string> costs;
  for (const PaperTables::Cost& c : p.true_costs) costs.push_back(c.names.front());
  std::vector<CellTrials> trials;
  for (std::size_t c = 0; c < costs.size(); ++c)
    for (std::size_t e = 0; e < p.environments.size(); ++e)
      for (std::size_t m = 0; m < p.methods.size(); ++m)
        trials.push_back(CellTrials{{p.relative[e][c][m]}, {0}, CostSelector::every(), 0});
  return tables_from_trials(costs, p.environments, p.methods, trials,
                            RelativeRule::resolution(p.printed_precision, "the printed precision of a relative cost"));
}

}  // namespace formbench
