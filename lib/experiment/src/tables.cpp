#include "formbench/experiment/tables.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "formbench/core/printf_text.hpp"

namespace formbench {

std::string format_number(double v) { return printf_text("%.9g", v); }

namespace {
std::size_t position(const std::vector<std::string>& names, const std::string& n) {
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin());
}

/// The row of true cost `c` (nullptr: every true cost) and environment `e` (nullptr: every
/// environment) of `m`. Cells, totals and overall rows are kept in (cost, environment, method)
/// order: look there first (the claims' bootstrap calls this millions of times), then scan (a
/// parsed tables.csv may lack cells).
const TableCell* lookup(const Tables& t, const std::string* c, const std::string* e, const std::string& m) {
  auto matches = [&](const TableCell& cell) {
    if (cell.method != m || cell.true_cost.is_every() != (c == nullptr) || cell.environment.has_value() != (e != nullptr))
      return false;
    return (!c || cell.true_cost.name() == *c) && (!e || *cell.environment == *e);
  };
  const std::size_t nm = t.methods.size(), mi = position(t.methods, m);
  if (mi < nm) {
    if (!c) {
      if (!e && mi < t.overall.size() && matches(t.overall[mi])) return &t.overall[mi];
    } else if (const std::size_t ci = position(t.true_costs, *c); ci < t.true_costs.size()) {
      if (!e) {
        const std::size_t k = ci * nm + mi;
        if (k < t.totals.size() && matches(t.totals[k])) return &t.totals[k];
      } else if (const std::size_t ei = position(t.environments, *e); ei < t.environments.size()) {
        const std::size_t k = (ci * t.environments.size() + ei) * nm + mi;
        if (k < t.cells.size() && matches(t.cells[k])) return &t.cells[k];
      }
    }
  }
  for (const auto* group : {&t.cells, &t.totals, &t.overall})
    for (const auto& cell : *group)
      if (matches(cell)) return &cell;
  return nullptr;
}
}  // namespace

const TableCell* Tables::find(const std::string& c, const std::string& e, const std::string& m) const {
  return lookup(*this, &c, &e, m);
}

const TableCell* Tables::find_total(const std::string& c, const std::string& m) const {
  return lookup(*this, &c, nullptr, m);
}

const TableCell* Tables::find_overall(const std::string& m) const { return lookup(*this, nullptr, nullptr, m); }

const TableCell* Tables::find_row(const TableCell& row) const {
  return lookup(*this, row.true_cost.is_every() ? nullptr : &row.true_cost.name(),
                row.environment ? &*row.environment : nullptr, row.method);
}

std::string true_cost_word(const TableCell& row) { return row.true_cost.word(); }
std::string environment_word(const TableCell& row) { return row.environment.value_or(kTotalEnvironmentWord); }

const TableCell* Tables::find_at(std::size_t ci, std::size_t ei, std::size_t mi) const {
  if (ci >= true_costs.size() || ei >= environments.size() || mi >= methods.size()) return nullptr;
  const std::size_t k = (ci * environments.size() + ei) * methods.size() + mi;
  if (cells_in_order) return &cells[k];
  if (k < cells.size()) {
    const TableCell& cell = cells[k];
    if (cell.method == methods[mi] && cell.environment == environments[ei] && cell.true_cost.is_one(true_costs[ci]))
      return &cell;
  }
  return find(true_costs[ci], environments[ei], methods[mi]);
}

std::vector<CellTrials> collect_cell_trials(const std::vector<std::string>& true_costs,
                                            const std::vector<std::string>& environments,
                                            const std::vector<std::string>& methods,
                                            const std::vector<RunRecord>& runs) {
  // Runs keyed by (cost, env, method) -> values by trial (a std::map keeps trial order fixed,
  // so sums are taken in the same order whatever order the runs finished in).
  std::map<std::tuple<std::string, std::string, std::string>, std::map<int, double>> values;
  std::map<std::tuple<std::string, std::string, std::string>, std::set<int>> failed;
  std::map<std::tuple<std::string, std::string, std::string>, std::set<std::string>> labels;  // run words
  for (const RunRecord& r : runs) {
    for (const std::string& c : true_costs) {
      if (!r.true_cost.selects(c)) continue;
      const auto key = std::make_tuple(c, r.environment, r.method);
      labels[key].insert(r.true_cost.run_word());
      if (!r.ok()) {
        failed[key].insert(r.trial);
        continue;
      }
      const std::optional<double> mean = r.mean(c);
      if (!mean) throw std::runtime_error("run " + r.id + " has no mean for true cost '" + c + "'");
      values[key][r.trial] = *mean;
    }
  }
  std::vector<CellTrials> out;
  for (const std::string& c : true_costs)
    for (const std::string& e : environments)
      for (const std::string& m : methods) {
        CellTrials cell;
        const auto key = std::make_tuple(c, e, m);
        if (auto it = failed.find(key); it != failed.end()) cell.failed = static_cast<int>(it->second.size());
        if (auto it = values.find(key); it != values.end())
          for (const auto& [k, v] : it->second) {
            cell.values.push_back(v);
            cell.trial_ids.push_back(k);
          }
        // Runs of one true cost per cell (enumerate_runs); a cell mixing them pairs with no other.
        if (auto it = labels.find(key); it != labels.end() && it->second.size() == 1)
          cell.runs_true_cost = CostSelector::from_run_word(*it->second.begin());
        out.push_back(std::move(cell));
      }
  return out;
}

void derive_relative_costs(Tables& t) {
  t.relative_rule.validate();
  const std::size_t n_methods = t.methods.size();
  for (std::size_t row = 0; row + n_methods <= t.cells.size(); row += n_methods) {
    const auto first = t.cells.begin() + static_cast<std::ptrdiff_t>(row);
    const auto last = first + static_cast<std::ptrdiff_t>(n_methods);
    std::optional<double> lowest_positive, best;
    for (auto it = first; it != last; ++it)
      if (it->mean) {
        if (!best || *it->mean < *best) best = *it->mean;
        if (*it->mean > 0 && (!lowest_positive || *it->mean < *lowest_positive)) lowest_positive = *it->mean;
      }
    for (auto it = first; it != last; ++it) {
      it->relative.reset();
      it->rank.reset();
      it->mean_rank.reset();
      if (!it->mean || !best) continue;
      it->relative = t.relative_rule.relative(*it->mean, *best, lowest_positive.value_or(0.0));
      // Rank among the row's methods with a mean: 1 + (methods strictly lower) + (ties - 1) / 2.
      double lower = 0, equal = 0;
      for (auto other = first; other != last; ++other)
        if (other->mean) {
          if (*other->mean < *it->mean) lower += 1;
          else if (*other->mean == *it->mean) equal += 1;
        }
      it->rank = 1.0 + lower + (equal - 1.0) / 2.0;
      it->mean_rank = it->rank;
    }
  }
  auto sum_into = [](TableCell& total, const TableCell& cell, int& ranked) {
    if (cell.relative) *total.relative += *cell.relative;
    if (cell.rank) {
      *total.rank += *cell.rank;
      ++ranked;
    }
    total.trials += cell.trials;
    total.failed += cell.failed;
  };
  auto finish = [](TableCell& total, int ranked) {
    if (ranked > 0) total.mean_rank = *total.rank / ranked;
  };
  t.totals.clear();
  t.overall.clear();
  // Cells are in (true cost, environment, method) order when the tables were built from trials
  // (the claims' bootstrap does that thousands of times): sum by index there, in the same order
  // as the scan by name, which a parsed tables.csv that may lack cells still needs.
  const std::size_t n_costs = t.true_costs.size(), n_envs = t.environments.size();
  const bool laid_out = t.cells_in_order || (t.cells.size() == n_costs * n_envs * n_methods && [&] {
    for (std::size_t k = 0; k < t.cells.size(); ++k)
      if (!t.cells[k].true_cost.is_one(t.true_costs[k / (n_envs * n_methods)]) ||
          t.cells[k].method != t.methods[k % n_methods])
        return false;
    return true;
  }());
  for (std::size_t c = 0; c < n_costs; ++c)
    for (std::size_t m = 0; m < n_methods; ++m) {
      TableCell total{CostSelector::one(t.true_costs[c]), std::nullopt, t.methods[m], {}, {}, 0.0, 0, 0, 0.0, {}, {}};
      int ranked = 0;
      if (laid_out) {
        for (std::size_t e = 0; e < n_envs; ++e) sum_into(total, t.cells[(c * n_envs + e) * n_methods + m], ranked);
      } else {
        for (const auto& cell : t.cells)
          if (cell.true_cost == total.true_cost && cell.method == total.method) sum_into(total, cell, ranked);
      }
      finish(total, ranked);
      t.totals.push_back(std::move(total));
    }
  // The overall row sums the totals (not the cells directly): the float order of the first version.
  for (std::size_t m = 0; m < n_methods; ++m) {
    TableCell all{CostSelector::every(), std::nullopt, t.methods[m], {}, {}, 0.0, 0, 0, 0.0, {}, {}};
    int ranked = 0;
    for (std::size_t c = 0; c < n_costs; ++c) {
      const TableCell& total = t.totals[c * n_methods + m];
      *all.relative += *total.relative;
      *all.rank += *total.rank;
      all.trials += total.trials;
      all.failed += total.failed;
    }
    if (laid_out) {
      for (std::size_t k = m; k < t.cells.size(); k += n_methods) ranked += t.cells[k].rank ? 1 : 0;
    } else {
      for (const auto& cell : t.cells)
        if (cell.method == all.method && cell.rank) ++ranked;
    }
    finish(all, ranked);
    t.overall.push_back(std::move(all));
  }
}

Tables tables_from_trials(const std::vector<std::string>& true_costs,
                          const std::vector<std::string>& environments,
                          const std::vector<std::string>& methods, const std::vector<CellTrials>& trials,
                          const RelativeRule& rule) {
  Tables t{true_costs, environments, methods, {}, {}, {}, {}, rule};
  if (trials.size() != true_costs.size() * environments.size() * methods.size())
    throw std::logic_error("tables_from_trials: one CellTrials per (true cost, environment, method) expected");
  t.cells.reserve(trials.size());
  std::size_t k = 0;
  for (const std::string& c : true_costs)
    for (const std::string& e : environments)
      for (const std::string& m : methods) {
        const CellTrials& in = trials[k++];
        TableCell cell{CostSelector::one(c), e, m, {}, {}, {}, 0, in.failed, {}, {}, {}};
        if (!in.values.empty()) {
          double sum = 0;
          for (double v : in.values) sum += v;
          const double n = static_cast<double>(in.values.size());
          const double mean = sum / n;
          double ss = 0;
          for (double v : in.values) ss += (v - mean) * (v - mean);
          cell.mean = mean;
          cell.std = in.values.size() > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
          cell.trials = static_cast<int>(in.values.size());
        }
        t.cells.push_back(std::move(cell));
      }
  t.cells_in_order = true;
  derive_relative_costs(t);
  return t;
}

Tables build_tables(const std::vector<std::string>& true_costs,
                    const std::vector<std::string>& environments,
                    const std::vector<std::string>& methods, const std::vector<RunRecord>& runs,
                    const RelativeRule& rule) {
  Tables t = tables_from_trials(true_costs, environments, methods,
                                collect_cell_trials(true_costs, environments, methods, runs), rule);
  // Safety: the mean of each counter over the distinct ok runs that score a row's cells (a run of
  // an "all" method scores every cost but counts once in the overall row).
  std::vector<std::map<std::string, double>> safety;  // per run, by name (none for a failed run)
  std::set<std::string> counters;
  for (const RunRecord& r : runs) {
    safety.push_back(r.safety_counters());
    for (const auto& [name, value] : safety.back()) counters.insert(name);
  }
  t.safety_counters.assign(counters.begin(), counters.end());
  if (counters.empty()) return t;
  auto scores = [](const RunRecord& r, const TableCell& row) {
    if (!r.ok() || r.method != row.method) return false;
    if (row.environment && r.environment != *row.environment) return false;
    return r.true_cost.is_every() || row.true_cost.selects(r.true_cost.name());
  };
  auto fill = [&](TableCell& row) {
    for (const std::string& name : t.safety_counters) {
      // Runs are summed in trial order of each (environment, true cost): the same order whatever
      // order they finished in, since `runs` follows the manifest's run list.
      double sum = 0;
      int n = 0;
      for (std::size_t k = 0; k < runs.size(); ++k)
        if (scores(runs[k], row))
          if (auto it = safety[k].find(name); it != safety[k].end()) {
            sum += it->second;
            ++n;
          }
      if (n > 0) row.safety[name] = sum / n;
    }
  };
  for (auto* group : {&t.cells, &t.totals, &t.overall})
    for (TableCell& row : *group) fill(row);
  return t;
}

namespace {
constexpr const char* kFixedHeader = "true_cost,environment,method,mean,std,relative,trials,failed";
constexpr const char* kSafetyPrefix = "safety_";

std::string opt(const std::optional<double>& v) { return v ? format_number(*v) : std::string(); }
nlohmann::json opt_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}
nlohmann::json cell_json(const Tables& t, const TableCell& c) {
  nlohmann::json safety = nlohmann::json::object();
  for (const std::string& name : t.safety_counters) {
    auto it = c.safety.find(name);
    safety[name] = it == c.safety.end() ? nlohmann::json(nullptr) : nlohmann::json(it->second);
  }
  return {{"mean", opt_json(c.mean)},         {"std", opt_json(c.std)},   {"relative", opt_json(c.relative)},
          {"trials", c.trials},               {"failed", c.failed},       {"rank", opt_json(c.rank)},
          {"mean_rank", opt_json(c.mean_rank)}, {"safety", safety}};
}
}  // namespace

std::vector<const TableCell*> table_rows(const Tables& t) {
  std::vector<const TableCell*> rows;
  for (const std::string& cost : t.true_costs) {
    for (const auto& c : t.cells)
      if (c.true_cost.name() == cost) rows.push_back(&c);
    for (const auto& c : t.totals)
      if (c.true_cost.name() == cost) rows.push_back(&c);
  }
  for (const auto& c : t.overall) rows.push_back(&c);
  return rows;
}

std::string tables_to_csv(const Tables& t) {
  std::ostringstream os;
  os << kFixedHeader << ",rank,mean_rank";
  for (const std::string& name : t.safety_counters) os << ',' << kSafetyPrefix << name;
  os << '\n';
  auto line = [&](const TableCell& c) {
    os << true_cost_word(c) << ',' << environment_word(c) << ',' << c.method << ',' << opt(c.mean) << ','
       << opt(c.std) << ',' << opt(c.relative) << ',' << c.trials << ',' << c.failed << ','
       << opt(c.rank) << ',' << opt(c.mean_rank);
    for (const std::string& name : t.safety_counters) {
      auto it = c.safety.find(name);
      os << ',' << (it == c.safety.end() ? std::string() : format_number(it->second));
    }
    os << '\n';
  };
  for (const TableCell* c : table_rows(t)) line(*c);
  return os.str();
}

std::string tables_to_json(const Tables& t) {
  nlohmann::json j;
  j["schema"] = "formbench.tables/2";
  j["relative_rule"] = t.relative_rule.describe();
  j["zero_rule"] = {{"name", to_string(t.relative_rule.zero_rule)},
                    {"floor", t.relative_rule.floor > 0 ? nlohmann::json(t.relative_rule.floor) : nlohmann::json(nullptr)},
                    {"basis", t.relative_rule.basis}};
  j["rank_rule"] =
      "rank = rank of mean among the methods for the same environment and true cost (1 = lowest, ties "
      "share the average rank); totals: rank = sum of the cells' ranks, mean_rank = that sum / ranked cells";
  j["safety_rule"] = "safety.<counter> = mean over the distinct ok runs that score the row's cells";
  j["true_costs"] = t.true_costs;
  j["environments"] = t.environments;
  j["methods"] = t.methods;
  j["safety_counters"] = t.safety_counters;
  nlohmann::json costs = nlohmann::json::object();
  for (const std::string& cost : t.true_costs) {
    nlohmann::json envs = nlohmann::json::object();
    for (const auto& c : t.cells)
      if (c.true_cost.name() == cost) envs[*c.environment][c.method] = cell_json(t, c);
    nlohmann::json totals = nlohmann::json::object();
    for (const auto& c : t.totals)
      if (c.true_cost.name() == cost) totals[c.method] = cell_json(t, c);
    costs[cost] = {{"environments", envs}, {"total", totals}};
  }
  j["tables"] = costs;
  nlohmann::json all = nlohmann::json::object();
  for (const auto& c : t.overall) all[c.method] = cell_json(t, c);
  j["all_total"] = all;
  return j.dump(2) + "\n";
}

std::string tables_to_markdown(const Tables& t) {
  std::ostringstream os;
  auto fixed = [](const std::optional<double>& v, int digits = 2) {
    if (!v) return std::string("n/a");
    std::ostringstream s;
    s << std::fixed << std::setprecision(digits) << *v;
    return s.str();
  };
  auto rel = [&](const std::optional<double>& v) { return fixed(v); };
  auto header = [&](const std::string& first, int leading = 1) {
    os << "| " << first << " |";
    for (const auto& m : t.methods) os << ' ' << m << " |";
    os << "\n|";
    for (int i = 0; i < leading; ++i) os << "---|";
    for (std::size_t i = 0; i < t.methods.size(); ++i) os << "---:|";
    os << '\n';
  };
  os << "Relative cost: " << t.relative_rule.describe() << ".\n\n";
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
    for (const std::string& m : t.methods) os << ' ' << rel(t.find_total(cost, m)->relative) << " |";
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
  for (const std::string& m : t.methods) os << ' ' << rel(t.find_overall(m)->relative) << " |";
  os << '\n';

  os << "\n### Mean rank (companion to the relative cost)\n\n"
        "Each method's rank by mean in every (environment, true cost) row (1 = best, ties share the\n"
        "average rank), averaged over the rows; the rank sum in brackets. Bounded by the number of\n"
        "methods, so no single row can dominate it.\n\n";
  header("true cost");
  auto rank_cell = [&](const TableCell* c) {
    return fixed(c->mean_rank) + " (" + (c->rank ? format_number(*c->rank) : std::string("n/a")) + ")";
  };
  for (const std::string& cost : t.true_costs) {
    os << "| " << cost << " |";
    for (const std::string& m : t.methods) os << ' ' << rank_cell(t.find_total(cost, m)) << " |";
    os << '\n';
  }
  os << "| **every true cost** |";
  for (const std::string& m : t.methods) os << ' ' << rank_cell(t.find_overall(m)) << " |";
  os << '\n';

  if (!t.safety_counters.empty()) {
    os << "\n### Safety (Robotarium counters, mean per run)\n\n"
          "Means over the runs that score each row (docs/results.md, runs/<id>.json `safety`); a method\n"
          "that observes the true cost has its own runs per true cost.\n";
    auto count = [&](const TableCell* c, const std::string& name) {
      auto it = c->safety.find(name);
      return it == c->safety.end() ? std::string("n/a") : fixed(it->second, 1);
    };
    for (const std::string& name : t.safety_counters) {
      os << "\n#### " << name << "\n\n";
      header("environment | true cost", 2);
      for (const std::string& e : t.environments)
        for (const std::string& cost : t.true_costs) {
          os << "| " << e << " | " << cost << " |";
          for (const std::string& m : t.methods) os << ' ' << count(t.find(cost, e, m), name) << " |";
          os << '\n';
        }
      os << "| **every run** | |";
      for (const std::string& m : t.methods) os << ' ' << count(t.find_overall(m), name) << " |";
      os << '\n';
    }
  }
  return os.str();
}

Tables tables_from_csv(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  auto split = [](const std::string& text) {
    std::vector<std::string> f;
    std::stringstream ss(text);
    std::string field;
    while (std::getline(ss, field, ',')) f.push_back(field);
    if (!text.empty() && text.back() == ',') f.emplace_back();
    return f;
  };
  const std::string fixed_header = kFixedHeader;
  if (!std::getline(in, line) || line.rfind(fixed_header, 0) != 0 ||
      (line.size() > fixed_header.size() && line[fixed_header.size()] != ','))
    throw std::runtime_error("not a formbench tables.csv (unexpected header)");
  // The first version had the 8 fixed columns only; later ones append rank, mean_rank, safety_*.
  const std::vector<std::string> header = split(line);
  Tables t;
  bool ranks = false;
  std::size_t next = 8;
  if (header.size() > next) {
    if (header.size() < 10 || header[8] != "rank" || header[9] != "mean_rank")
      throw std::runtime_error("tables.csv: expected rank,mean_rank after the failed column");
    ranks = true;
    next = 10;
  }
  for (std::size_t k = next; k < header.size(); ++k) {
    if (header[k].rfind(kSafetyPrefix, 0) != 0 || header[k].size() == std::string(kSafetyPrefix).size())
      throw std::runtime_error("tables.csv: unexpected column '" + header[k] + "'");
    t.safety_counters.push_back(header[k].substr(std::string(kSafetyPrefix).size()));
  }
  auto add_unique = [](std::vector<std::string>& v, const std::string& s) {
    if (std::find(v.begin(), v.end(), s) == v.end()) v.push_back(s);
  };
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    const std::vector<std::string> f = split(line);
    if (f.size() != header.size())
      throw std::runtime_error("tables.csv line " + std::to_string(lineno) + ": expected " +
                               std::to_string(header.size()) + " fields");
    auto num = [&](const std::string& s) -> std::optional<double> {
      if (s.empty()) return std::nullopt;
      return std::stod(s);
    };
    TableCell c{CostSelector::from_word(f[0]),
                f[1] == kTotalEnvironmentWord ? std::nullopt : std::optional<std::string>(f[1]),
                f[2], num(f[3]), num(f[4]), num(f[5]), std::stoi(f[6]), std::stoi(f[7]), {}, {}, {}};
    if (ranks) {
      c.rank = num(f[8]);
      c.mean_rank = num(f[9]);
    }
    for (std::size_t k = 0; k < t.safety_counters.size(); ++k)
      if (auto v = num(f[next + k])) c.safety[t.safety_counters[k]] = *v;
    if (c.true_cost.is_every()) {
      t.overall.push_back(c);
    } else if (!c.environment) {
      t.totals.push_back(c);
    } else {
      t.cells.push_back(c);
      add_unique(t.true_costs, c.true_cost.name());
      add_unique(t.environments, *c.environment);
    }
    add_unique(t.methods, c.method);
  }
  return t;
}

Tables tables_from_json(const nlohmann::json& j) {
  auto fail = [](const std::string& what) -> void { throw std::runtime_error("tables.json: " + what); };
  try {
    const std::string schema = j.at("schema").get<std::string>();
    if (schema != "formbench.tables/1" && schema != "formbench.tables/2") fail("unknown schema '" + schema + "'");
    Tables t;
    t.true_costs = j.at("true_costs").get<std::vector<std::string>>();
    t.environments = j.at("environments").get<std::vector<std::string>>();
    t.methods = j.at("methods").get<std::vector<std::string>>();
    if (j.contains("safety_counters")) t.safety_counters = j.at("safety_counters").get<std::vector<std::string>>();
    t.relative_rule = RelativeRule::lowest_positive();  // the only rule of formbench.tables/1
    if (schema == "formbench.tables/2") {
      const nlohmann::json& z = j.at("zero_rule");
      const std::optional<ZeroRule> found = enum_from_string<ZeroRule>(z.at("name").get<std::string>());
      if (!found) fail("unknown zero_rule.name");
      const ZeroRule rule = *found;
      const double floor = z.at("floor").is_null() ? 0.0 : z.at("floor").get<double>();
      const std::string basis = z.at("basis").get<std::string>();
      t.relative_rule = rule == ZeroRule::kResolutionFloor ? RelativeRule::resolution(floor, basis)
                                                           : RelativeRule::lowest_positive(floor, basis);
    }
    auto number = [](const nlohmann::json& v) -> std::optional<double> {
      if (v.is_null()) return std::nullopt;
      return v.get<double>();
    };
    auto cell = [&](const nlohmann::json& v, const CostSelector& c, const std::optional<std::string>& e,
                    const std::string& m) {
      TableCell out{c, e, m, number(v.at("mean")), number(v.at("std")), number(v.at("relative")),
                    v.at("trials").get<int>(), v.at("failed").get<int>(), {}, {}, {}};
      if (v.contains("rank")) out.rank = number(v.at("rank"));
      if (v.contains("mean_rank")) out.mean_rank = number(v.at("mean_rank"));
      if (v.contains("safety"))
        for (const auto& [name, value] : v.at("safety").items())
          if (!value.is_null()) out.safety[name] = value.get<double>();
      return out;
    };
    for (const std::string& c : t.true_costs)
      for (const std::string& e : t.environments)
        for (const std::string& m : t.methods)
          t.cells.push_back(cell(j.at("tables").at(c).at("environments").at(e).at(m), CostSelector::one(c), e, m));
    for (const std::string& c : t.true_costs)
      for (const std::string& m : t.methods)
        t.totals.push_back(cell(j.at("tables").at(c).at("total").at(m), CostSelector::one(c), std::nullopt, m));
    for (const std::string& m : t.methods)
      t.overall.push_back(cell(j.at("all_total").at(m), CostSelector::every(), std::nullopt, m));
    return t;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("tables.json: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("tables.json: ") + e.what());
  }
}

}  // namespace formbench
