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

/// A method name of the folder at `key`.
void check_method(const std::string& key, const std::string& name, const Tables& t) {
  if (!contains(t.methods, name))
    throw FieldError(key, "'" + name + "' is not a method of the result folder (methods: " + join(t.methods) + ")");
}

void check_methods(const std::string& key, const std::vector<std::string>& names, const Tables& t) {
  for (const std::string& n : names) check_method(key, n, t);
}

void check_not_empty(const std::string& key, const std::vector<std::string>& names, const char* what) {
  if (names.empty()) throw FieldError(key, std::string("needs at least one ") + what);
}

}  // namespace

void ClaimParameterFields::validate() const {
  if (environments) check_not_empty("environments", *environments, "environment");
  switch (form) {
    case ClaimForm::kMethodsAgainstBaselines:
      check_not_empty("methods", methods, "method");
      check_not_empty("baselines", baselines, "method");
      for (const std::string& m : methods)
        if (contains(baselines, m)) throw FieldError("baselines", "'" + m + "' is also one of the methods");
      break;
    case ClaimForm::kMethodAgainstOthers:
      if (others) {
        check_not_empty("others", *others, "method");
        if (contains(*others, method)) throw FieldError("others", "must not name the claim's method '" + method + "'");
      }
      break;
    case ClaimForm::kMethodAgainstReference:
      if (reference == method) throw FieldError("reference", "must differ from method");
      break;
  }
}

void ClaimKindRef::read_field(YamlReader& reader, const std::string& key) {
  kind_ = find_claim_kind(
      reader.choice(key, claim_kind_names(), kind_ ? std::optional<std::string>(kind_->name()) : std::nullopt));
}

ClaimParameters resolve_claim_parameters(const ClaimParameterFields& f, const Tables& t) {
  ClaimParameters p;
  p.true_cost = CostSelector::from_word(f.true_cost);
  if (!p.true_cost.is_every() && !contains(t.true_costs, p.true_cost.name()))
    throw FieldError("true_cost", "'" + p.true_cost.name() + "' is not a true cost of the result folder (true costs: " +
                                      join(t.true_costs) + "; " + kEveryTrueCostWord + " = every one)");
  p.environments = f.environments.value_or(t.environments);
  for (const std::string& e : p.environments)
    if (!contains(t.environments, e))
      throw FieldError("environments", "'" + e + "' is not an environment of the result folder (environments: " +
                                           join(t.environments) + ")");
  switch (f.form) {
    case ClaimForm::kMethodsAgainstBaselines:
      check_methods("methods", f.methods, t);
      check_methods("baselines", f.baselines, t);
      p.methods = f.methods;
      p.others = f.baselines;
      break;
    case ClaimForm::kMethodAgainstOthers:
      check_method("method", f.method, t);
      p.methods = {f.method};
      if (f.others) {
        check_methods("others", *f.others, t);
        p.others = *f.others;
      } else {
        for (const std::string& m : t.methods)
          if (m != f.method) p.others.push_back(m);
        if (p.others.empty()) throw FieldError("method", "the result folder has no other method to compare with");
      }
      break;
    case ClaimForm::kMethodAgainstReference:
      check_method("method", f.method, t);
      check_method("reference", f.reference, t);
      p.methods = {f.method};
      p.others = {f.reference};
      break;
  }
  return p;
}

ClaimParameterFields claim_parameter_fields(const ClaimParameters& p, ClaimForm form) {
  ClaimParameterFields f;
  f.form = form;
  f.true_cost = p.true_cost.word();
  f.environments = p.environments;
  if (form == ClaimForm::kMethodsAgainstBaselines) {
    f.methods = p.methods;
    f.baselines = p.others;
  } else {
    f.method = p.methods.at(0);
    if (form == ClaimForm::kMethodAgainstOthers) f.others = p.others;
    else f.reference = p.others.at(0);
  }
  return f;
}

namespace {

/// mean_reduction and least_reduction: methods P against baselines S, pair by pair.
class Reduction : public ClaimKind {
 public:
  ClaimForm form() const override { return ClaimForm::kMethodsAgainstBaselines; }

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
  ClaimForm form() const override { return ClaimForm::kMethodAgainstOthers; }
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
  ClaimForm form() const override { return ClaimForm::kMethodAgainstReference; }
  double value(const Tables& t, const ClaimParameters& p) const override {
    return relative_total(t, p.methods[0], p) / relative_total(t, p.others[0], p);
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
