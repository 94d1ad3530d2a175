#include "formbench/experiment/tables.hpp"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

namespace formbench {

std::string format_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

const TableCell* Tables::find(const std::string& c, const std::string& e, const std::string& m) const {
  auto scan = [&](const std::vector<TableCell>& v) -> const TableCell* {
    for (const auto& cell : v)
      if (cell.true_cost == c && cell.environment == e && cell.method == m) return &cell;
    return nullptr;
  };
  if (const auto* x = scan(cells)) return x;
  if (const auto* x = scan(totals)) return x;
  return scan(overall);
}

Tables build_tables(const std::vector<std::string>& true_costs,
                    const std::vector<std::string>& environments,
                    const std::vector<std::string>& methods, const std::vector<RunOutcome>& runs) {
  Tables t{true_costs, environments, methods, {}, {}, {}};
  // Runs keyed by (cost, env, method) -> values by trial (a std::map keeps trial order fixed,
  // so sums are taken in the same order whatever order the runs finished in).
  std::map<std::tuple<std::string, std::string, std::string>, std::map<int, double>> values;
  std::map<std::tuple<std::string, std::string, std::string>, std::set<int>> failed;
  for (const RunOutcome& r : runs) {
    for (const std::string& c : true_costs) {
      if (r.true_cost != kAllTrueCosts && r.true_cost != c) continue;
      const auto key = std::make_tuple(c, r.environment, r.method);
      if (!r.ok) {
        failed[key].insert(r.trial);
        continue;
      }
      if (!r.means.contains(c) || !r.means[c].is_number())
        throw std::runtime_error("run " + r.id + " has no mean for true cost '" + c + "'");
      values[key][r.trial] = r.means[c].get<double>();
    }
  }
  for (const std::string& c : true_costs) {
    for (const std::string& e : environments) {
      std::vector<TableCell> row;
      for (const std::string& m : methods) {
        TableCell cell{c, e, m, {}, {}, {}, 0, 0};
        const auto key = std::make_tuple(c, e, m);
        if (auto it = failed.find(key); it != failed.end()) cell.failed = static_cast<int>(it->second.size());
        if (auto it = values.find(key); it != values.end() && !it->second.empty()) {
          double sum = 0;
          for (const auto& [k, v] : it->second) sum += v;
          const double n = static_cast<double>(it->second.size());
          const double mean = sum / n;
          double ss = 0;
          for (const auto& [k, v] : it->second) ss += (v - mean) * (v - mean);
          cell.mean = mean;
          cell.std = it->second.size() > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
          cell.trials = static_cast<int>(it->second.size());
        }
        row.push_back(cell);
      }
      std::optional<double> lowest_positive;
      bool any = false;
      for (const auto& cell : row)
        if (cell.mean) {
          any = true;
          if (*cell.mean > 0 && (!lowest_positive || *cell.mean < *lowest_positive)) lowest_positive = *cell.mean;
        }
      for (auto& cell : row) {
        if (!cell.mean || !any) continue;
        cell.relative = lowest_positive ? *cell.mean / *lowest_positive : 1.0;
      }
      t.cells.insert(t.cells.end(), row.begin(), row.end());
    }
    for (const std::string& m : methods) {
      TableCell total{c, "TOTAL", m, {}, {}, 0.0, 0, 0};
      for (const auto& cell : t.cells)
        if (cell.true_cost == c && cell.method == m) {
          if (cell.relative) *total.relative += *cell.relative;
          total.trials += cell.trials;
          total.failed += cell.failed;
        }
      t.totals.push_back(total);
    }
  }
  for (const std::string& m : methods) {
    TableCell all{"ALL", "TOTAL", m, {}, {}, 0.0, 0, 0};
    for (const auto& total : t.totals)
      if (total.method == m) {
        *all.relative += *total.relative;
        all.trials += total.trials;
        all.failed += total.failed;
      }
    t.overall.push_back(all);
  }
  return t;
}

namespace {
std::string opt(const std::optional<double>& v) { return v ? format_number(*v) : std::string(); }
nlohmann::json opt_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}
nlohmann::json cell_json(const TableCell& c) {
  return {{"mean", opt_json(c.mean)}, {"std", opt_json(c.std)}, {"relative", opt_json(c.relative)},
          {"trials", c.trials},       {"failed", c.failed}};
}
}  // namespace

std::string tables_to_csv(const Tables& t) {
  std::ostringstream os;
  os << "true_cost,environment,method,mean,std,relative,trials,failed\n";
  auto line = [&](const TableCell& c) {
    os << c.true_cost << ',' << c.environment << ',' << c.method << ',' << opt(c.mean) << ','
       << opt(c.std) << ',' << opt(c.relative) << ',' << c.trials << ',' << c.failed << '\n';
  };
  for (const std::string& cost : t.true_costs) {
    for (const auto& c : t.cells)
      if (c.true_cost == cost) line(c);
    for (const auto& c : t.totals)
      if (c.true_cost == cost) line(c);
  }
  for (const auto& c : t.overall) line(c);
  return os.str();
}

std::string tables_to_json(const Tables& t) {
  nlohmann::json j;
  j["schema"] = "formbench.tables/1";
  j["relative_rule"] =
      "relative = mean / lowest positive mean among methods for the same environment and true cost; "
      "a mean of 0 gives relative 0; all means 0 gives relative 1";
  j["true_costs"] = t.true_costs;
  j["environments"] = t.environments;
  j["methods"] = t.methods;
  nlohmann::json costs = nlohmann::json::object();
  for (const std::string& cost : t.true_costs) {
    nlohmann::json envs = nlohmann::json::object();
    for (const auto& c : t.cells)
      if (c.true_cost == cost) envs[c.environment][c.method] = cell_json(c);
    nlohmann::json totals = nlohmann::json::object();
    for (const auto& c : t.totals)
      if (c.true_cost == cost) totals[c.method] = cell_json(c);
    costs[cost] = {{"environments", envs}, {"total", totals}};
  }
  j["tables"] = costs;
  nlohmann::json all = nlohmann::json::object();
  for (const auto& c : t.overall) all[c.method] = cell_json(c);
  j["all_total"] = all;
  return j.dump(2) + "\n";
}

std::string tables_to_markdown(const Tables& t) {
  std::ostringstream os;
  auto rel = [](const std::optional<double>& v) {
    if (!v) return std::string("n/a");
    std::ostringstream s;
    s << std::fixed << std::setprecision(2) << *v;
    return s.str();
  };
  auto header = [&](const std::string& first, int leading = 1) {
    os << "| " << first << " |";
    for (const auto& m : t.methods) os << ' ' << m << " |";
    os << "\n|";
    for (int i = 0; i < leading; ++i) os << "---|";
    for (std::size_t i = 0; i < t.methods.size(); ++i) os << "---:|";
    os << '\n';
  };
  for (const std::string& cost : t.true_costs) {
    os << "### Relative " << cost << " cost\n\n";
    header("environment");
    for (const std::string& e : t.environments) {
      os << "| " << e << " |";
      for (const std::string& m : t.methods) {
        const TableCell* c = t.find(cost, e, m);
        os << ' ' << rel(c->relative);
        if (c->failed) os << " (" << c->failed << " failed)";
        os << " |";
      }
      os << '\n';
    }
    os << "| **Total Sum** |";
    for (const std::string& m : t.methods) os << ' ' << rel(t.find(cost, "TOTAL", m)->relative) << " |";
    os << "\n\nMean (std) over trials:\n\n";
    header("environment");
    for (const std::string& e : t.environments) {
      os << "| " << e << " |";
      for (const std::string& m : t.methods) {
        const TableCell* c = t.find(cost, e, m);
        os << ' ' << (c->mean ? format_number(*c->mean) + " (" + format_number(*c->std) + ")" : "n/a") << " |";
      }
      os << '\n';
    }
    os << '\n';
  }
  os << "### Relative cost over every true cost (Table 2 layout)\n\n";
  header("environment | true cost", 2);
  for (const std::string& e : t.environments)
    for (const std::string& cost : t.true_costs) {
      os << "| " << e << " | " << cost << " |";
      for (const std::string& m : t.methods) os << ' ' << rel(t.find(cost, e, m)->relative) << " |";
      os << '\n';
    }
  os << "| **Total Sum** | |";
  for (const std::string& m : t.methods) os << ' ' << rel(t.find("ALL", "TOTAL", m)->relative) << " |";
  os << '\n';
  return os.str();
}

Tables tables_from_csv(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  if (!std::getline(in, line) || line != "true_cost,environment,method,mean,std,relative,trials,failed")
    throw std::runtime_error("not a formbench tables.csv (unexpected header)");
  Tables t;
  auto add_unique = [](std::vector<std::string>& v, const std::string& s) {
    if (std::find(v.begin(), v.end(), s) == v.end()) v.push_back(s);
  };
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string field;
    while (std::getline(ss, field, ',')) f.push_back(field);
    if (!line.empty() && line.back() == ',') f.emplace_back();
    if (f.size() != 8) throw std::runtime_error("tables.csv line " + std::to_string(lineno) + ": expected 8 fields");
    auto num = [&](const std::string& s) -> std::optional<double> {
      if (s.empty()) return std::nullopt;
      return std::stod(s);
    };
    TableCell c{f[0], f[1], f[2], num(f[3]), num(f[4]), num(f[5]), std::stoi(f[6]), std::stoi(f[7])};
    if (c.true_cost == "ALL") {
      t.overall.push_back(c);
    } else if (c.environment == "TOTAL") {
      t.totals.push_back(c);
    } else {
      t.cells.push_back(c);
      add_unique(t.true_costs, c.true_cost);
      add_unique(t.environments, c.environment);
    }
    add_unique(t.methods, c.method);
  }
  return t;
}

}  // namespace formbench
