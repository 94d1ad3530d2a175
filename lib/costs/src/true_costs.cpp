#include "formbench/costs/true_costs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "formbench/core/join.hpp"
#include "formbench/core/registry.hpp"
#include "formbench/costs/line_of_sight.hpp"

namespace formbench {
namespace {

double protection_value(const TrueCostInput& in) {
  if (in.terms.threats == 0) return 0.0;
  const double t = static_cast<double>(in.terms.threats);
  if (in.config.protection_normalisation == ProtectionNormalisation::kSumOverThreats)
    return (in.terms.protection_raw + t) / 2.0;
  return (in.terms.protection_raw + t) / (2.0 * t);
}
double protection_raw_value(const TrueCostInput& in) { return in.terms.protection_raw; }
double obstacle_value(const TrueCostInput& in) { return in.terms.inverse_distance_sum; }
double obstacle_within_radius_value(const TrueCostInput& in) { return in.terms.within_radius_sum; }
double obstacle_nearest_value(const TrueCostInput& in) { return in.terms.nearest_sum; }
double violation_value(const TrueCostInput& in) {
  return static_cast<double>(in.terms.uncovered_threats + in.terms.pairs_within_tau_o);
}

std::vector<TrueCostDefinition>& registry() {
  static std::vector<TrueCostDefinition> entries{
      {"protection", "1",
       "(c1 + T) / (2T) in [0, 1] (or (c1 + T) / 2 with protection_normalisation: sum_over_threats), "
       "c1 of eq. (protection_cost)",
       {"tau_p", "los_epsilon_m", "protection_normalisation"}, true, &protection_value},
      {"protection_raw", "cosine sum", "c1 of eq. (protection_cost) in [-T, T] (diagnostic)",
       {"los_epsilon_m"}, false, &protection_raw_value},
      {"obstacle", "1/m", "c2 of eq. (obstacle_cost), distances floored at obstacle_distance_floor_m",
       {"obstacle_distance_floor_m"}, true, &obstacle_value},
      {"violation", "count", "c3 of eq. (violation_cost)", {"tau_p", "tau_o_m", "los_epsilon_m"}, true,
       &violation_value},
      {"obstacle_within_radius", "1/m",
       "c2 over agent-obstacle pairs closer than obstacle_radius_m, each shifted by 1/r (a reading)",
       {"obstacle_distance_floor_m", "obstacle_radius_m"}, true, &obstacle_within_radius_value},
      {"obstacle_nearest", "1/m", "sum over agents of 1/d to the nearest obstacle (a reading of c2)",
       {"obstacle_distance_floor_m"}, true, &obstacle_nearest_value},
  };
  return entries;
}

}  // namespace

TrueCostTerms true_cost_terms(const Eigen::Ref<const Eigen::Matrix2Xd>& agents,
                              const CostContext& context, const TrueCostConfig& config) {
  TrueCostTerms terms;
  for (const Vec2& threat : context.threat_positions()) {
    double best = 1.0;  // min over an empty set of agents: not covered
    for (Eigen::Index j = 0; j < agents.cols(); ++j) {
      const Vec2 agent = agents.col(j);
      best = std::min(best, line_of_sight(threat - agent, context.payload - agent,
                                          config.los_epsilon_m));
    }
    terms.protection_raw += best;
    if (best > config.protection_threshold_tau_p) ++terms.uncovered_threats;
    ++terms.threats;
  }
  const double floor = config.obstacle_distance_floor_m;
  const double inverse_radius = 1.0 / config.obstacle_radius_m;
  const auto obstacles = context.obstacle_positions();
  // Obstacles outer, agents inner: the printed c2's summation order (its bits) stays as it was.
  for (const Vec2& obstacle : obstacles) {
    for (Eigen::Index j = 0; j < agents.cols(); ++j) {
      const double distance = (obstacle - agents.col(j)).norm();
      if (distance < floor) ++terms.obstacle_crossings;
      if (distance < config.obstacle_threshold_tau_o_m) ++terms.pairs_within_tau_o;
      const double inverse = 1.0 / std::max(distance, floor);
      terms.inverse_distance_sum += inverse;
      terms.within_radius_sum += std::max(0.0, inverse - inverse_radius);
    }
  }
  if (!obstacles.empty()) {
    for (Eigen::Index j = 0; j < agents.cols(); ++j) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const Vec2& obstacle : obstacles) nearest = std::min(nearest, (obstacle - agents.col(j)).norm());
      terms.nearest_sum += 1.0 / std::max(nearest, floor);
    }
  }
  return terms;
}

const std::vector<TrueCostDefinition>& true_cost_registry() { return registry(); }

bool register_true_cost(TrueCostDefinition definition) {
  add_entry(registry(), &TrueCostDefinition::name, std::move(definition), "true cost", &TrueCostDefinition::value,
            "value");
  return true;
}

std::vector<std::string> true_cost_names() {
  return entry_names(registry(), &TrueCostDefinition::name, [](const TrueCostDefinition& d) { return d.tabulated; });
}

int true_cost_index(const std::string& name) {
  const TrueCostDefinition* d = find_entry(registry(), &TrueCostDefinition::name, name);
  return d ? static_cast<int>(d - registry().data()) : -1;
}

const TrueCostDefinition& true_cost(const std::string& name) {
  const int i = true_cost_index(name);
  if (i < 0) throw std::invalid_argument("unknown true cost '" + name + "'; known: " + join(true_cost_names()));
  return registry()[static_cast<std::size_t>(i)];
}

double evaluate_true_cost(const TrueCostDefinition& cost,
                          const Eigen::Ref<const Eigen::Matrix2Xd>& agents,
                          const CostContext& context, const TrueCostConfig& config) {
  const TrueCostTerms terms = true_cost_terms(agents, context, config);
  return cost.value(TrueCostInput{agents, context, config, terms});
}

TrueCostTerms evaluate_true_costs(const Eigen::Ref<const Eigen::Matrix2Xd>& agents,
                                  const CostContext& context, const TrueCostConfig& config,
                                  std::span<double> values) {
  const auto& all = registry();
  if (values.size() != all.size())
    throw std::invalid_argument("evaluate_true_costs needs one slot per registered true cost");
  const TrueCostTerms terms = true_cost_terms(agents, context, config);
  const TrueCostInput input{agents, context, config, terms};
  for (std::size_t i = 0; i < all.size(); ++i) values[i] = all[i].value(input);
  return terms;
}

double TrueCostValues::at(const std::string& name) const {
  const TrueCostDefinition& cost = true_cost(name);
  return values[static_cast<std::size_t>(true_cost_index(cost.name))];
}

TrueCostValues evaluate_true_costs(const Eigen::Ref<const Eigen::Matrix2Xd>& agents,
                                   const CostContext& context, const TrueCostConfig& config) {
  TrueCostValues out;
  out.values.resize(registry().size());
  out.terms = evaluate_true_costs(agents, context, config, out.values);
  return out;
}

}  // namespace formbench
