#include "formbench/experiment/claim_kinds.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <memory>
#include <sstream>

#include "formbench/core/join.hpp"
#include "formbench/core/yaml_reader.hpp"

namespace formbench {
namespace {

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
  p.true_cost = CostSelector::from_word(r.string("true_cost"));
  if (!p.true_cost.is_every() && !contains(t.true_costs, p.true_cost.name()))
    r.fail("true_cost", "'" + p.true_cost.name() + "' is not a true cost of the result folder (true costs: " +
                            join(t.true_costs) + "; " + kEveryTrueCostWord + " = every one)");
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
  return {{"true_cost", p.true_cost.word()}, {"environments", p.environments}};
}

/// mean_reduction and least_reduction: methods P against baselines S, pair by pair.
class Reduction : public ClaimKind {
 public:
  ClaimParameters read(YamlReader& r, const Tables& t) const override {
    ClaimParameters p = read_scope(r, t);
    p.methods = method_list(r, "methods", t);
    p.others = method_list(r, "baselines", t);
    for (const std::string& m : p.methods)
      if (contains(p.others, m)) r.fail("baselines", "'" + m + "' is also one of the methods");
    return p;
  }
  nlohmann::json to_json(const ClaimParameters& p) const override {
    nlohmann::json j = scope_json(p);
    j["methods"] = p.methods;
    j["baselines"] = p.others;
    return j;
  }

 protected:
  /// 1 - T(p) / T(s) for every pair, methods outer.
  static std::vector<double> reductions(const Tables& t, const ClaimParameters& p) {
    std::vector<double> out;
    for (const std::string& m : p.methods)
      for (const std::string& s : p.others) out.push_back(1.0 - relative_total(t, m, p) / relative_total(t, s, p));
    return out;
  }
};

class MeanReduction final : public Reduction {
 public:
  const char* name() const override { return "mean_reduction"; }
  double value(const Tables& t, const ClaimParameters& p) const override {
    double sum = 0;
    const std::vector<double> r = reductions(t, p);
    for (double v : r) sum += v;
    return sum / static_cast<double>(r.size());
  }
};

class LeastReduction final : public Reduction {
 public:
  const char* name() const override { return "least_reduction"; }
  double value(const Tables& t, const ClaimParameters& p) const override {
    double v = std::numeric_limits<double>::infinity();
    for (double r : reductions(t, p)) v = std::isnan(r) ? r : std::min(v, r);
    return v;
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
};

class WorstRatio final : public OneAgainstOthers {
 public:
  const char* name() const override { return "worst_ratio"; }
  double value(const Tables& t, const ClaimParameters& p) const override {
    double worst = -std::numeric_limits<double>::infinity();
    for (const std::string& o : p.others) worst = std::max(worst, relative_total(t, o, p));
    return relative_total(t, p.methods[0], p) / worst;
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
    return p;
  }
  double value(const Tables& t, const ClaimParameters& p) const override {
    return relative_total(t, p.methods[0], p) / relative_total(t, p.others[0], p);
  }
  nlohmann::json to_json(const ClaimParameters& p) const override {
    nlohmann::json j = scope_json(p);
    j["method"] = p.methods[0];
    j["reference"] = p.others[0];
    return j;
  }
};

const std::vector<std::unique_ptr<ClaimKind>>& registry() {
  static const std::vector<std::unique_ptr<ClaimKind>> kinds = [] {
    std::vector<std::unique_ptr<ClaimKind>> k;
    k.push_back(std::make_unique<MeanReduction>());
    k.push_back(std::make_unique<LeastReduction>());
    k.push_back(std::make_unique<LeadMargin>());
    k.push_back(std::make_unique<WorstRatio>());
    k.push_back(std::make_unique<Ratio>());
    return k;
  }();
  return kinds;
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
  // total and overall rows, so T2 over every environment is the overall total bit for bit.
  auto position = [](const std::vector<std::string>& names, const std::string& name, std::size_t guess) {
    if (guess < names.size() && names[guess] == name) return guess;  // a resample's slots: the claim's order
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  const std::size_t mi = position(t.methods, method, 0);
  std::vector<std::size_t> eis(p.environments.size());
  for (std::size_t j = 0; j < eis.size(); ++j) eis[j] = position(t.environments, p.environments[j], j);
  double sum = 0;
  for (std::size_t ci = 0; ci < t.true_costs.size(); ++ci) {
    if (!p.true_cost.selects(t.true_costs[ci])) continue;
    double per_cost = 0;
    for (std::size_t ei : eis)
      if (const TableCell* cell = t.find_at(ci, ei, mi); cell && cell->relative) per_cost += *cell->relative;
    sum += per_cost;
  }
  return sum;
}

}  // namespace formbench
