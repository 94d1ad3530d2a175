#include "formbench/experiment/claim_kinds.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <memory>
#include <sstream>

#include "formbench/core/yaml_reader.hpp"

namespace formbench {
namespace {

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string two(double v) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << v;
  return s.str();
}

bool contains(const std::vector<std::string>& names, const std::string& n) {
  return std::find(names.begin(), names.end(), n) != names.end();
}

/// A method name of the folder at `key`; `index` >= 0 for an element of a list.
void check_method(const YamlReader& r, const std::string& key, const std::string& name, const Tables& t) {
  if (!contains(t.methods, name))
    r.fail(key, "'" + name + "' is not a method of the result folder (methods: " + join(t.methods) + ")");
}

std::vector<std::string> method_list(YamlReader& r, const std::string& key, const Tables& t) {
  std::vector<std::string> names = r.strings(key);
  if (names.empty()) r.fail(key, "needs at least one method");
  for (const std::string& n : names) check_method(r, key, n, t);
  return names;
}

/// The fields every kind has: true_cost and environments.
ClaimParameters read_scope(YamlReader& r, const Tables& t) {
  ClaimParameters p;
  p.true_cost = r.string("true_cost");
  if (p.true_cost != "ALL" && !contains(t.true_costs, p.true_cost))
    r.fail("true_cost", "'" + p.true_cost + "' is not a true cost of the result folder (true costs: " +
                            join(t.true_costs) + "; ALL = every one)");
  if (r.has("environments")) {
    p.environments = r.strings("environments");
    if (p.environments.empty()) r.fail("environments", "needs at least one environment");
    for (const std::string& e : p.environments)
      if (!contains(t.environments, e))
        r.fail("environments", "'" + e + "' is not an environment of the result folder (environments: " +
                                   join(t.environments) + ")");
  } else {
    p.environments = t.environments;
  }
  return p;
}

/// `others` when given, else every method of the folder but `method`.
std::vector<std::string> read_others(YamlReader& r, const std::string& method, const Tables& t) {
  std::vector<std::string> others;
  if (r.has("others")) {
    others = method_list(r, "others", t);
    if (contains(others, method)) r.fail("others", "must not name the claim's method '" + method + "'");
  } else {
    for (const std::string& m : t.methods)
      if (m != method) others.push_back(m);
    if (others.empty()) r.fail("method", "the result folder has no other method to compare with");
  }
  return others;
}

nlohmann::json scope_json(const ClaimParameters& p) {
  return {{"true_cost", p.true_cost}, {"environments", p.environments}};
}

std::string ranks_of(const Tables& t, const std::vector<std::string>& methods, const ClaimParameters& p,
                     RankOpinion& o) {
  std::string out;
  for (const std::string& m : methods) {
    o.mean_ranks[m] = mean_rank(t, m, p);
    out += (out.empty() ? "" : ", ") + m + " " + two(o.mean_ranks[m]);
  }
  return out;
}

class MeanReduction final : public ClaimKind {
 public:
  const char* name() const override { return "mean_reduction"; }
  ClaimParameters read(YamlReader& r, const Tables& t) const override {
    ClaimParameters p = read_scope(r, t);
    p.methods = method_list(r, "methods", t);
    p.others = method_list(r, "baselines", t);
    for (const std::string& m : p.methods)
      if (contains(p.others, m)) r.fail("baselines", "'" + m + "' is also one of the methods");
    return p;
  }
  double value(const Tables& t, const ClaimParameters& p) const override {
    double sum = 0;
    for (const std::string& m : p.methods)
      for (const std::string& s : p.others) sum += 1.0 - relative_total(t, m, p) / relative_total(t, s, p);
    return sum / static_cast<double>(p.methods.size() * p.others.size());
  }
  RankOpinion rank_opinion(const Tables& t, const ClaimParameters& p) const override {
    RankOpinion o;
    auto mean_of = [&](const std::vector<std::string>& ms) {
      double s = 0;
      for (const std::string& m : ms) s += mean_rank(t, m, p);
      return s / static_cast<double>(ms.size());
    };
    const double a = mean_of(p.methods), b = mean_of(p.others);
    o.holds = a < b;
    o.rule = "mean rank of " + join(p.methods) + " " + two(a) + (o.holds ? " < " : " >= ") + "of " +
             join(p.others) + " " + two(b) + " (" + ranks_of(t, p.methods, p, o) + "; " +
             ranks_of(t, p.others, p, o) + ")";
    return o;
  }
  nlohmann::json to_json(const ClaimParameters& p) const override {
    nlohmann::json j = scope_json(p);
    j["methods"] = p.methods;
    j["baselines"] = p.others;
    return j;
  }
};

/// lead_margin and worst_ratio: one method against the others.
class OneAgainstOthers : public ClaimKind {
 public:
  ClaimParameters read(YamlReader& r, const Tables& t) const override {
    ClaimParameters p = read_scope(r, t);
    p.methods = {r.string("method")};
    check_method(r, "method", p.methods[0], t);
    p.others = read_others(r, p.methods[0], t);
    return p;
  }
  nlohmann::json to_json(const ClaimParameters& p) const override {
    nlohmann::json j = scope_json(p);
    j["method"] = p.methods[0];
    j["others"] = p.others;
    return j;
  }

 protected:
  /// Whether `method`'s R is strictly below (lowest) or above (!lowest) every other's.
  RankOpinion extreme_rank(const Tables& t, const ClaimParameters& p, bool lowest) const {
    RankOpinion o;
    const std::string& m = p.methods[0];
    const double r = mean_rank(t, m, p);
    o.holds = true;
    for (const std::string& other : p.others) {
      const double q = mean_rank(t, other, p);
      o.holds = o.holds && (lowest ? r < q : r > q);
    }
    o.rule = m + (o.holds ? " has the " : " does not have the ") + (lowest ? "lowest" : "highest") +
             " mean rank (" + ranks_of(t, p.methods, p, o) + "; " + ranks_of(t, p.others, p, o) + ")";
    return o;
  }
};

class LeadMargin final : public OneAgainstOthers {
 public:
  const char* name() const override { return "lead_margin"; }
  double value(const Tables& t, const ClaimParameters& p) const override {
    double v = std::numeric_limits<double>::infinity();
    for (const std::string& o : p.others)
      v = std::min(v, 1.0 - relative_total(t, p.methods[0], p) / relative_total(t, o, p));
    return v;
  }
  RankOpinion rank_opinion(const Tables& t, const ClaimParameters& p) const override {
    return extreme_rank(t, p, true);
  }
};

class WorstRatio final : public OneAgainstOthers {
 public:
  const char* name() const override { return "worst_ratio"; }
  double value(const Tables& t, const ClaimParameters& p) const override {
    double worst = -std::numeric_limits<double>::infinity();
    for (const std::string& o : p.others) worst = std::max(worst, relative_total(t, o, p));
    return relative_total(t, p.methods[0], p) / worst;
  }
  RankOpinion rank_opinion(const Tables& t, const ClaimParameters& p) const override {
    return extreme_rank(t, p, false);
  }
};

class Ratio final : public ClaimKind {
 public:
  const char* name() const override { return "ratio"; }
  ClaimParameters read(YamlReader& r, const Tables& t) const override {
    ClaimParameters p = read_scope(r, t);
    p.methods = {r.string("method")};
    check_method(r, "method", p.methods[0], t);
    p.others = {r.string("reference")};
    check_method(r, "reference", p.others[0], t);
    if (p.others[0] == p.methods[0]) r.fail("reference", "must differ from method");
    p.rank_tolerance = r.number_in("rank_tolerance", 0, 1e9, 0.5);
    return p;
  }
  double value(const Tables& t, const ClaimParameters& p) const override {
    return relative_total(t, p.methods[0], p) / relative_total(t, p.others[0], p);
  }
  RankOpinion rank_opinion(const Tables& t, const ClaimParameters& p) const override {
    RankOpinion o;
    const double a = mean_rank(t, p.methods[0], p), b = mean_rank(t, p.others[0], p);
    o.mean_ranks = {{p.methods[0], a}, {p.others[0], b}};
    o.holds = std::fabs(a - b) <= p.rank_tolerance;
    o.rule = "|mean rank " + p.methods[0] + " " + two(a) + " - " + p.others[0] + " " + two(b) + "| = " +
             two(std::fabs(a - b)) + (o.holds ? " <= " : " > ") + two(p.rank_tolerance);
    return o;
  }
  nlohmann::json to_json(const ClaimParameters& p) const override {
    nlohmann::json j = scope_json(p);
    j["method"] = p.methods[0];
    j["reference"] = p.others[0];
    j["rank_tolerance"] = p.rank_tolerance;
    return j;
  }
};

const std::vector<std::unique_ptr<ClaimKind>>& registry() {
  static const std::vector<std::unique_ptr<ClaimKind>> kinds = [] {
    std::vector<std::unique_ptr<ClaimKind>> k;
    k.push_back(std::make_unique<MeanReduction>());
    k.push_back(std::make_unique<LeadMargin>());
    k.push_back(std::make_unique<WorstRatio>());
    k.push_back(std::make_unique<Ratio>());
    return k;
  }();
  return kinds;
}

/// The cells of `p`: (true cost, environment) pairs.
template <class F>
void for_each_cell(const Tables& t, const std::string& method, const ClaimParameters& p, F&& f) {
  for (const std::string& c : t.true_costs) {
    if (p.true_cost != "ALL" && p.true_cost != c) continue;
    for (const std::string& e : p.environments)
      if (const TableCell* cell = t.find(c, e, method)) f(*cell);
  }
}

}  // namespace

const ClaimKind* find_claim_kind(const std::string& name) {
  for (const auto& k : registry())
    if (name == k->name()) return k.get();
  return nullptr;
}

std::vector<std::string> claim_kind_names() {
  std::vector<std::string> names;
  for (const auto& k : registry()) names.push_back(k->name());
  return names;
}

double relative_total(const Tables& t, const std::string& method, const ClaimParameters& p) {
  // Per true cost over the environments, then over the true costs: the order of the tables'
  // TOTAL and ALL rows, so T2 over every environment is the ALL total bit for bit.
  double sum = 0;
  for (const std::string& c : t.true_costs) {
    if (p.true_cost != "ALL" && p.true_cost != c) continue;
    double per_cost = 0;
    for (const std::string& e : p.environments)
      if (const TableCell* cell = t.find(c, e, method); cell && cell->relative) per_cost += *cell->relative;
    sum += per_cost;
  }
  return sum;
}

double mean_rank(const Tables& t, const std::string& method, const ClaimParameters& p) {
  double sum = 0;
  int n = 0;
  for_each_cell(t, method, p, [&](const TableCell& c) {
    if (c.rank) {
      sum += *c.rank;
      ++n;
    }
  });
  return n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace formbench
