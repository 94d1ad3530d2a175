#include "formbench/costs/true_costs.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "formbench/costs/line_of_sight.hpp"

namespace formbench {
namespace {

struct ProtectionTerms {
  double raw = 0.0;      // c1
  int uncovered = 0;     // threats with min_j los > tau_p
  int threats = 0;
};

ProtectionTerms protection_terms(const Eigen::Ref<const Eigen::Matrix2Xd>& agents,
                                 const CostContext& context, const TrueCostConfig& config) {
  ProtectionTerms terms;
  for (const Vec2& threat : context.threat_positions()) {
    double best = 1.0;  // min over an empty set of agents: not covered
    for (Eigen::Index j = 0; j < agents.cols(); ++j) {
      const Vec2 agent = agents.col(j);
      best = std::min(best, line_of_sight(threat - agent, context.payload - agent,
                                          config.los_epsilon_m));
    }
    terms.raw += best;
    if (best > config.protection_threshold_tau_p) ++terms.uncovered;
    ++terms.threats;
  }
  return terms;
}

struct ObstacleTerms {
  double inverse_distance_sum = 0.0;  // c2
  int crossings = 0;                  // distance < floor
  int too_close = 0;                  // distance < tau_o
};

ObstacleTerms obstacle_terms(const Eigen::Ref<const Eigen::Matrix2Xd>& agents,
                             const CostContext& context, const TrueCostConfig& config) {
  ObstacleTerms terms;
  for (const Vec2& obstacle : context.obstacle_positions()) {
    for (Eigen::Index j = 0; j < agents.cols(); ++j) {
      const double distance = (obstacle - agents.col(j)).norm();
      if (distance < config.obstacle_distance_floor_m) ++terms.crossings;
      if (distance < config.obstacle_threshold_tau_o_m) ++terms.too_close;
      terms.inverse_distance_sum += 1.0 / std::max(distance, config.obstacle_distance_floor_m);
    }
  }
  return terms;
}

double normalised_protection(const ProtectionTerms& terms) {
  if (terms.threats == 0) return 0.0;
  const double t = static_cast<double>(terms.threats);
  return (terms.raw + t) / (2.0 * t);
}

class ProtectionTrueCost final : public TrueCost {
 public:
  explicit ProtectionTrueCost(const TrueCostConfig& config) : config_(config) {}
  std::string name() const override { return "protection"; }
  double value(const Eigen::Ref<const Eigen::Matrix2Xd>& agents,
               const CostContext& context) const override {
    return normalised_protection(protection_terms(agents, context, config_));
  }

 private:
  TrueCostConfig config_;
};

class ObstacleTrueCost final : public TrueCost {
 public:
  explicit ObstacleTrueCost(const TrueCostConfig& config) : config_(config) {}
  std::string name() const override { return "obstacle"; }
  double value(const Eigen::Ref<const Eigen::Matrix2Xd>& agents,
               const CostContext& context) const override {
    return obstacle_terms(agents, context, config_).inverse_distance_sum;
  }

 private:
  TrueCostConfig config_;
};

class ViolationTrueCost final : public TrueCost {
 public:
  explicit ViolationTrueCost(const TrueCostConfig& config) : config_(config) {}
  std::string name() const override { return "violation"; }
  double value(const Eigen::Ref<const Eigen::Matrix2Xd>& agents,
               const CostContext& context) const override {
    return static_cast<double>(protection_terms(agents, context, config_).uncovered +
                               obstacle_terms(agents, context, config_).too_close);
  }

 private:
  TrueCostConfig config_;
};

std::string known_names() {
  std::string text;
  for (const std::string& name : true_cost_names()) text += (text.empty() ? "" : ", ") + name;
  return text;
}

}  // namespace

void TrueCostConfig::validate() const {
  if (!std::isfinite(protection_threshold_tau_p) || protection_threshold_tau_p < -1.0 ||
      protection_threshold_tau_p > 1.0) {
    throw std::invalid_argument(
        "protection_threshold_tau_p is a cosine and must lie in [-1, 1], got " +
        std::to_string(protection_threshold_tau_p));
  }
  if (!std::isfinite(obstacle_threshold_tau_o_m) || obstacle_threshold_tau_o_m < 0.0) {
    throw std::invalid_argument("obstacle_threshold_tau_o_m must be a finite distance >= 0, got " +
                                std::to_string(obstacle_threshold_tau_o_m));
  }
  if (!std::isfinite(obstacle_distance_floor_m) || obstacle_distance_floor_m <= 0.0) {
    throw std::invalid_argument(
        "obstacle_distance_floor_m must be a finite distance > 0 (1/d needs a floor), got " +
        std::to_string(obstacle_distance_floor_m));
  }
  if (!std::isfinite(los_epsilon_m) || los_epsilon_m < 0.0) {
    throw std::invalid_argument("los_epsilon_m must be a finite length >= 0, got " +
                                std::to_string(los_epsilon_m));
  }
}

TrueCostValues evaluate_true_costs(const Eigen::Ref<const Eigen::Matrix2Xd>& agents,
                                   const CostContext& context, const TrueCostConfig& config) {
  const ProtectionTerms protection = protection_terms(agents, context, config);
  const ObstacleTerms obstacle = obstacle_terms(agents, context, config);
  TrueCostValues values;
  values.protection = normalised_protection(protection);
  values.protection_raw = protection.raw;
  values.obstacle = obstacle.inverse_distance_sum;
  values.violation = static_cast<double>(protection.uncovered + obstacle.too_close);
  values.obstacle_crossings = obstacle.crossings;
  return values;
}

double true_cost_value(const TrueCostValues& values, const std::string& name) {
  if (name == "protection") return values.protection;
  if (name == "obstacle") return values.obstacle;
  if (name == "violation") return values.violation;
  throw std::invalid_argument("unknown true cost '" + name + "'; known: " + known_names());
}

const std::vector<std::string>& true_cost_names() {
  static const std::vector<std::string> names{"protection", "obstacle", "violation"};
  return names;
}

std::unique_ptr<TrueCost> make_true_cost(const std::string& name, const TrueCostConfig& config) {
  config.validate();
  if (name == "protection") return std::make_unique<ProtectionTrueCost>(config);
  if (name == "obstacle") return std::make_unique<ObstacleTrueCost>(config);
  if (name == "violation") return std::make_unique<ViolationTrueCost>(config);
  throw std::invalid_argument("unknown true cost '" + name + "'; known: " + known_names());
}

}  // namespace formbench
