#include "formbench/experiment/paper_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "formbench/core/join.hpp"
#include "formbench/core/printf_text.hpp"

namespace formbench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string decimals(double v, int digits = 2) {
  if (!std::isfinite(v)) return "n/a";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

std::string significant(const std::optional<double>& v) {
  if (!v) return "n/a";
  return printf_text("%.3g", *v);
}

/// The methods whose value is the least (exact ties share it); none when no value.
template <class Get>
std::vector<std::string> best_of(const std::vector<std::string>& methods, Get value) {
  std::optional<double> least;
  for (std::size_t m = 0; m < methods.size(); ++m)
    if (auto v = value(m); v && (!least || *v < *least)) least = v;
  std::vector<std::string> out;
  for (std::size_t m = 0; m < methods.size(); ++m)
    if (auto v = value(m); v && least && *v == *least) out.push_back(methods[m]);
  return out;
}

nlohmann::json numbers_json(const std::vector<double>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : v) a.push_back(std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr));
  return a;
}
nlohmann::json optional_numbers_json(const std::vector<std::optional<double>>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& x : v) a.push_back(x ? nlohmann::json(*x) : nlohmann::json(nullptr));
  return a;
}
nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json per_method(const std::vector<std::string>& methods, const std::vector<double>& v) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t m = 0; m < methods.size(); ++m) j[methods[m]] = finite_or_null(v[m]);
  return j;
}

}  // namespace

double kendall_tau_b(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("kendall_tau_b: lists of different lengths");
  double concordant = 0, discordant = 0, ties_x = 0, ties_y = 0, pairs = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      pairs += 1;
      const double dx = x[i] - x[j], dy = y[i] - y[j];
      if (dx == 0) ties_x += 1;
      if (dy == 0) ties_y += 1;
      if (dx == 0 || dy == 0) continue;
      ((dx > 0) == (dy > 0) ? concordant : discordant) += 1;
    }
  const double denominator = std::sqrt((pairs - ties_x) * (pairs - ties_y));
  return denominator > 0 ? (concordant - discordant) / denominator : kNaN;
}

std::string PaperComparison::summary() const {
  if (!applicable) return "no comparison with the paper: " + reason;
  std::ostringstream os;
  os << "best method agrees in " << agreeing << " of " << rows.size() << " rows (Table 1: " << table1_agreeing
     << " of " << table1_rows << "); Kendall's tau-b: mean over rows " << decimals(mean_tau_b) << " (" << tau_rows
     << " rows defined), pooled over cells " << decimals(pooled_tau_b);
  return os.str();
}

PaperComparison compare_with_paper(const PaperTables& paper, const Tables& ours) {
  PaperComparison out;
  out.paper_file = paper.file;
  out.methods = paper.methods;
  out.raw_printed_columns = paper.raw_printed_columns;
  const std::size_t nm = paper.methods.size();
  out.paper_table1.assign(nm, 0.0);
  out.our_table1.assign(nm, 0.0);
  out.paper_table2.assign(nm, 0.0);
  out.our_table2.assign(nm, 0.0);
  out.mean_tau_b = out.pooled_tau_b = kNaN;
  for (const std::string& m : paper.methods)
    if (std::find(ours.methods.begin(), ours.methods.end(), m) == ours.methods.end()) {
      out.reason = "the folder has no method '" + m + "' (the paper's methods: " + join(paper.methods) + ")";
      return out;
    }
  std::vector<double> pooled_paper, pooled_ours;
  double tau_sum = 0;
  for (std::size_t e = 0; e < paper.environments.size(); ++e) {
    const std::string& env = paper.environments[e];
    const bool have_env = std::find(ours.environments.begin(), ours.environments.end(), env) != ours.environments.end();
    for (std::size_t c = 0; c < paper.true_costs.size(); ++c) {
      const PaperTables::Cost& cost = paper.true_costs[c];
      std::string name;
      for (const std::string& n : cost.names)
        if (name.empty() && std::find(ours.true_costs.begin(), ours.true_costs.end(), n) != ours.true_costs.end()) name = n;
      if (!have_env || name.empty()) {
        out.missing.push_back(env + " " + cost.label);
        continue;
      }
      PaperRow row;
      row.environment = env;
      row.label = cost.label;
      row.true_cost = name;
      row.table1 = c == paper.table1_cost;
      row.paper = paper.relative[e][c];
      if (!paper.raw.empty()) row.paper_raw = paper.raw[e][c];
      for (const std::string& m : paper.methods) {
        const TableCell* cell = ours.find(name, env, m);
        row.ours.push_back(cell ? cell->relative : std::nullopt);
        row.our_means.push_back(cell ? cell->mean : std::nullopt);
      }
      row.paper_best = best_of(paper.methods, [&](std::size_t m) { return std::optional<double>(row.paper[m]); });
      row.our_best = best_of(paper.methods, [&](std::size_t m) { return row.ours[m]; });
      row.agree = row.paper_best.size() == 1 && row.our_best.size() == 1 && row.paper_best == row.our_best;
      // tau-b over the methods both tables have a value for.
      std::vector<double> x, y;
      for (std::size_t m = 0; m < nm; ++m)
        if (row.ours[m]) {
          x.push_back(row.paper[m]);
          y.push_back(*row.ours[m]);
          pooled_paper.push_back(row.paper[m]);
          pooled_ours.push_back(*row.ours[m]);
        }
      row.tau_b = kendall_tau_b(x, y);
      if (std::isfinite(row.tau_b)) {
        tau_sum += row.tau_b;
        ++out.tau_rows;
      }
      for (std::size_t m = 0; m < nm; ++m) {
        const double o = row.ours[m].value_or(0.0);  // as in the tables' totals
        out.paper_table2[m] += row.paper[m];
        out.our_table2[m] += o;
        if (row.table1) {
          out.paper_table1[m] += row.paper[m];
          out.our_table1[m] += o;
        }
      }
      out.agreeing += row.agree ? 1 : 0;
      if (row.table1) {
        ++out.table1_rows;
        out.table1_agreeing += row.agree ? 1 : 0;
      }
      out.rows.push_back(std::move(row));
    }
  }
  if (out.rows.empty()) {
    out.reason = "the folder has none of the paper's rows (environments " + join(paper.environments) + ")";
    return out;
  }
  out.applicable = true;
  if (out.missing.empty()) {
    out.printed_table1 = paper.table1_total;
    out.printed_table2 = paper.table2_total;
  }
  if (out.tau_rows > 0) out.mean_tau_b = tau_sum / out.tau_rows;
  out.pooled_tau_b = kendall_tau_b(pooled_paper, pooled_ours);
  return out;
}

nlohmann::json to_json(const PaperComparison& c) {
  auto printed = [&](const std::vector<double>& v) {
    return v.empty() ? nlohmann::json(nullptr) : per_method(c.methods, v);
  };
  nlohmann::json rows = nlohmann::json::array();
  for (const PaperRow& r : c.rows)
    rows.push_back({{"environment", r.environment},
                    {"label", r.label},
                    {"true_cost", r.true_cost},
                    {"table1", r.table1},
                    {"paper_relative", numbers_json(r.paper)},
                    {"our_relative", optional_numbers_json(r.ours)},
                    {"paper_best", r.paper_best},
                    {"our_best", r.our_best},
                    {"best_agrees", r.agree},
                    {"kendall_tau_b", finite_or_null(r.tau_b)},
                    {"paper_raw_mean", r.paper_raw.empty() ? nlohmann::json(nullptr) : numbers_json(r.paper_raw)},
                    {"our_mean", optional_numbers_json(r.our_means)}});
  return {{"paper_tables", c.paper_file},
          {"applicable", c.applicable},
          {"reason", c.reason},
          {"methods", c.methods},
          {"raw_printed_columns", c.raw_printed_columns},
          {"rank_correlation", "Kendall tau-b"},
          {"rows", rows},
          {"missing_rows", c.missing},
          {"best_agrees", c.agreeing},
          {"rows_compared", c.rows.size()},
          {"table1_best_agrees", c.table1_agreeing},
          {"table1_rows", c.table1_rows},
          {"kendall_tau_b", {{"mean_over_rows", finite_or_null(c.mean_tau_b)},
                             {"rows_defined", c.tau_rows},
                             {"pooled", finite_or_null(c.pooled_tau_b)}}},
          {"totals", {{"table1", {{"paper", per_method(c.methods, c.paper_table1)},
                                  {"ours", per_method(c.methods, c.our_table1)},
                                  {"paper_printed", printed(c.printed_table1)}}},
                      {"table2", {{"paper", per_method(c.methods, c.paper_table2)},
                                  {"ours", per_method(c.methods, c.our_table2)},
                                  {"paper_printed", printed(c.printed_table2)}}}}},
          {"summary", c.summary()}};
}

std::string to_text(const PaperComparison& c) {
  std::ostringstream os;
  os << "paper against ours, row by row (" << c.paper_file << "; rank correlation: Kendall's tau-b)\n";
  if (!c.applicable) {
    os << c.summary() << "\n";
    return os.str();
  }
  const int w = 7;
  auto row_name = [](const PaperRow& r) { return r.environment + " " + r.label + " (" + r.true_cost + ")"; };
  std::size_t name_width = 4;
  for (const PaperRow& r : c.rows) name_width = std::max(name_width, row_name(r).size());
  const int nw = static_cast<int>(name_width) + 2;
  os << std::left << std::setw(nw) << "" << std::setw(20) << "best: paper / ours" << std::setw(7) << "agree"
     << std::setw(7) << "tau-b" << "relative cost, paper | ours (" << join(c.methods, " ") << ")\n";
  for (const PaperRow& r : c.rows) {
    const std::string best = (r.paper_best.empty() ? "-" : join(r.paper_best, "=")) + " / " +
                             (r.our_best.empty() ? "-" : join(r.our_best, "="));
    os << std::setw(nw) << row_name(r) << std::setw(20) << best << std::setw(7) << (r.agree ? "yes" : "no")
       << std::setw(7) << decimals(r.tau_b) << std::right;
    for (double v : r.paper) os << std::setw(w) << decimals(v);
    os << " |";
    for (const auto& v : r.ours) os << std::setw(w) << (v ? decimals(*v) : "n/a");
    os << std::left << "\n";
  }
  os << c.summary() << "\n";
  if (!c.missing.empty()) os << "rows of the paper the folder lacks: " << join(c.missing) << "\n";
  const int tw = 9, lw = std::max(nw, 24);
  os << "\n" << std::setw(lw) << "totals over these rows" << std::right;
  for (const std::string& m : c.methods) os << std::setw(tw) << m;
  os << "\n";
  auto totals = [&](const std::string& label, const std::vector<double>& v) {
    os << std::left << std::setw(lw) << label << std::right;
    for (double x : v) os << std::setw(tw) << decimals(x);
    os << "\n";
  };
  totals("Table 1, paper", c.paper_table1);
  totals("Table 1, ours", c.our_table1);
  if (!c.printed_table1.empty()) totals("Table 1, paper printed", c.printed_table1);
  totals("Table 2, paper", c.paper_table2);
  totals("Table 2, ours", c.our_table2);
  if (!c.printed_table2.empty()) totals("Table 2, paper printed", c.printed_table2);
  if (!c.raw_printed_columns.empty()) {
    os << std::left << "\nraw means per step, ours | the commented-out \"Average True Cost\" (its columns "
       << join(c.raw_printed_columns, ", ") << " are " << join(c.methods, ", ") << ")\n";
    for (const PaperRow& r : c.rows) {
      os << std::left << std::setw(nw) << row_name(r) << std::right;
      for (const auto& v : r.our_means) os << std::setw(w + 1) << significant(v);
      os << " |";
      for (double v : r.paper_raw) os << std::setw(w) << significant(v);
      os << "\n";
    }
  }
  os << std::left;
  return os.str();
}

}  // namespace formbench
