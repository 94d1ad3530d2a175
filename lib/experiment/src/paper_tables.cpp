#include "formbench/experiment/paper_tables.hpp"

#include <algorithm>

#include "formbench/core/join.hpp"
#include "formbench/core/yaml_reader.hpp"

namespace formbench {
namespace {

std::size_t index_in(const YamlReader& r, const std::string& key, const std::vector<std::string>& names,
                     const std::string& name, const std::string& what) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) r.fail(key, "'" + name + "' is not one of the " + what + " (" + join(names) + ")");
  return static_cast<std::size_t>(it - names.begin());
}

/// Rows keyed by environment, each a map of cost label -> one value per method.
std::vector<std::vector<std::vector<double>>> cost_rows(YamlReader& rows, const PaperTables& p) {
  std::vector<std::vector<std::vector<double>>> out;
  for (const std::string& e : p.environments) {
    YamlReader env = rows.child(e);
    std::vector<std::vector<double>> costs;
    for (const PaperTables::Cost& c : p.true_costs) costs.push_back(env.numbers(c.label, p.methods.size()));
    env.finish();
    out.push_back(std::move(costs));
  }
  rows.finish();
  return out;
}

}  // namespace

PaperTables load_paper_tables(const std::filesystem::path& file) {
  YamlReader r(load_yaml_file(file), file.string());
  PaperTables p;
  p.file = file.string();
  p.methods = r.strings("methods");
  if (p.methods.empty()) r.fail("methods", "needs at least one method");
  p.environments = r.strings("environments");
  if (p.environments.empty()) r.fail("environments", "needs at least one environment");
  std::vector<std::string> labels;
  for (YamlReader& c : r.children("true_costs")) {
    PaperTables::Cost cost{c.string("label"), c.strings("names")};
    if (cost.names.empty()) c.fail("names", "needs at least one true cost name");
    if (std::find(labels.begin(), labels.end(), cost.label) != labels.end()) c.fail("label", "given twice");
    labels.push_back(cost.label);
    c.finish();
    p.true_costs.push_back(std::move(cost));
  }
  if (p.true_costs.empty()) r.fail("true_costs", "needs at least one true cost");
  p.printed_precision = r.number("printed_precision");
  if (!(p.printed_precision > 0)) r.fail("printed_precision", "must be positive");

  YamlReader t1 = r.child("table1");
  p.table1_cost = index_in(t1, "true_cost", labels, t1.string("true_cost"), "true_costs labels");
  YamlReader t1_rows = t1.child("rows");
  for (const std::string& e : p.environments) p.table1.push_back(t1_rows.numbers(e, p.methods.size()));
  t1_rows.finish();
  p.table1_total = t1.numbers("total_sum", p.methods.size());
  t1.finish();

  YamlReader t2 = r.child("table2");
  YamlReader t2_rows = t2.child("rows");
  p.table2 = cost_rows(t2_rows, p);
  p.table2_total = t2.numbers("total_sum", p.methods.size());
  t2.finish();

  p.relative = p.table2;
  if (r.has("corrections"))
    for (YamlReader& c : r.children("corrections")) {
      PaperTables::Correction fix;
      if (c.string("table") != "table2") c.fail("table", "only Table 2 rows can be corrected ('table2')");
      fix.environment = c.string("environment");
      const std::size_t e = index_in(c, "environment", p.environments, fix.environment, "environments");
      fix.true_cost = c.string("true_cost");
      const std::size_t k = index_in(c, "true_cost", labels, fix.true_cost, "true_costs labels");
      if (c.string("use") != "table1") c.fail("use", "a row is corrected from Table 1 ('table1')");
      if (k != p.table1_cost) c.fail("true_cost", "only Table 1's true cost (" + labels[p.table1_cost] + ") is in Table 1");
      fix.why = c.string("why");
      c.finish();
      p.relative[e][k] = p.table1[e];
      p.corrections.push_back(std::move(fix));
    }

  if (r.has("average_true_cost")) {
    YamlReader a = r.child("average_true_cost");
    p.raw_printed_columns = a.strings("printed_columns");
    if (p.raw_printed_columns.size() != p.methods.size())
      a.fail("printed_columns", "needs one name per method (" + std::to_string(p.methods.size()) + ")");
    const std::vector<std::string> ours = a.strings("methods");
    if (ours.size() != p.methods.size()) a.fail("methods", "needs one of our method names per printed column");
    std::vector<std::size_t> column_of(p.methods.size());  // our method -> printed column
    for (std::size_t k = 0; k < ours.size(); ++k)
      column_of[index_in(a, "methods", p.methods, ours[k], "methods")] = k;
    YamlReader rows = a.child("rows");
    const auto printed = cost_rows(rows, p);
    a.finish();
    p.raw = printed;
    for (std::size_t e = 0; e < printed.size(); ++e)
      for (std::size_t c = 0; c < printed[e].size(); ++c)
        for (std::size_t m = 0; m < p.methods.size(); ++m) p.raw[e][c][m] = printed[e][c][column_of[m]];
  }
  r.finish();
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
