#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "formbench/costs/basis_function.hpp"

namespace formbench {
namespace {

// Each function is written once as evaluate<with_gradient>, so value() and
// value_and_gradient() cannot drift apart; value() skips the gradient work.
using AgentsRef = Eigen::Ref<const Eigen::Matrix2Xd>;
using GradientRef = Eigen::Ref<Eigen::Matrix2Xd>;

// The payload is a single entity, always a neighbour.
constexpr NeighbourSpec kEveryone{};

// w(|x - q|) exp(-zeta |x - q|^2) and, when asked, its gradient with respect to x.
template <bool with_gradient>
double weighted_gaussian(const Vec2& x, const Vec2& q, double zeta, const NeighbourSpec& neighbours,
                         Vec2* d_x) {
  const Vec2 r = x - q;
  const double d2 = r.squaredNorm();
  const double distance = std::sqrt(d2);
  const NeighbourWeight w = neighbour_weight(neighbours, distance);
  if (w.weight == 0.0 && w.derivative_per_m == 0.0) {
    if constexpr (with_gradient) d_x->setZero();
    return 0.0;
  }
  const double e = std::exp(-zeta * d2);
  if constexpr (with_gradient) {
    *d_x = (-2.0 * zeta * w.weight * e) * r;
    // w' is nonzero only inside the cutoff band, where distance >= r - h > 0.
    if (w.derivative_per_m != 0.0) *d_x += (w.derivative_per_m * e / distance) * r;
  }
  return w.weight * e;
}

class ProximityBasis final : public BasisFunction {
 public:
  std::string name() const override { return "proximity"; }
  double value(const AgentsRef& x, const CostContext& context) const override {
    return evaluate<false>(x, context, nullptr);
  }
  double value_and_gradient(const AgentsRef& x, const CostContext& context,
                            GradientRef grad) const override {
    return evaluate<true>(x, context, &grad);
  }

 private:
  template <bool with_gradient>
  double evaluate(const AgentsRef& x, const CostContext& context, GradientRef* grad) const {
    double sum = 0.0;
    for (Eigen::Index i = 0; i < x.cols(); ++i) {
      const Vec2 r = x.col(i) - context.payload;
      sum += r.squaredNorm();
      if constexpr (with_gradient) grad->col(i) = 2.0 * r;
    }
    return sum;
  }
};

class ProtectionBasis final : public BasisFunction {
 public:
  explicit ProtectionBasis(const BasisSpec& spec) : spec_(spec) {}
  std::string name() const override { return "protection"; }
  double value(const AgentsRef& x, const CostContext& context) const override {
    return evaluate<false>(x, context, nullptr);
  }
  double value_and_gradient(const AgentsRef& x, const CostContext& context,
                            GradientRef grad) const override {
    return evaluate<true>(x, context, &grad);
  }

 private:
  template <bool with_gradient>
  double evaluate(const AgentsRef& x, const CostContext& context, GradientRef* grad) const {
    double sum = 0.0;
    for (Eigen::Index i = 0; i < x.cols(); ++i) {
      const Vec2 agent = x.col(i);
      const Vec2 to_payload = context.payload - agent;
      Vec2 g_i = Vec2::Zero();
      for (const Vec2& threat : context.threat_positions()) {
        const Vec2 to_threat = threat - agent;
        const double distance = to_threat.norm();
        const NeighbourWeight w = neighbour_weight(spec_.neighbours, distance);
        if (w.weight == 0.0 && w.derivative_per_m == 0.0) continue;
        if constexpr (with_gradient) {
          Vec2 d_a, d_b;
          const double los =
              line_of_sight_with_gradient(to_threat, to_payload, spec_.los_epsilon_m, d_a, d_b);
          sum += w.weight * los;
          // Both arguments are (entity - agent), so d/dx = -(d/da + d/db).
          g_i -= w.weight * (d_a + d_b);
          if (w.derivative_per_m != 0.0) g_i -= (w.derivative_per_m * los / distance) * to_threat;
        } else {
          sum += w.weight * line_of_sight(to_threat, to_payload, spec_.los_epsilon_m);
        }
      }
      if constexpr (with_gradient) grad->col(i) = g_i;
    }
    return sum;
  }

  BasisSpec spec_;
};

class ObstacleBasis final : public BasisFunction {
 public:
  explicit ObstacleBasis(const BasisSpec& spec) : spec_(spec) {}
  std::string name() const override { return "obstacle"; }
  double value(const AgentsRef& x, const CostContext& context) const override {
    return evaluate<false>(x, context, nullptr);
  }
  double value_and_gradient(const AgentsRef& x, const CostContext& context,
                            GradientRef grad) const override {
    return evaluate<true>(x, context, &grad);
  }

 private:
  template <bool with_gradient>
  double evaluate(const AgentsRef& x, const CostContext& context, GradientRef* grad) const {
    double sum = 0.0;
    for (Eigen::Index i = 0; i < x.cols(); ++i) {
      const Vec2 agent = x.col(i);
      Vec2 g_i = Vec2::Zero();
      for (const Vec2& obstacle : context.obstacle_positions()) {
        Vec2 d_x;
        sum += weighted_gaussian<with_gradient>(agent, obstacle, spec_.zeta_per_m2,
                                                spec_.neighbours, &d_x);
        if constexpr (with_gradient) g_i += d_x;
      }
      if constexpr (with_gradient) grad->col(i) = g_i;
    }
    return sum;
  }

  BasisSpec spec_;
};

class AgentAvoidanceBasis final : public BasisFunction {
 public:
  explicit AgentAvoidanceBasis(const BasisSpec& spec) : spec_(spec) {}
  std::string name() const override { return "agent_avoidance"; }
  double value(const AgentsRef& x, const CostContext& context) const override {
    return evaluate<false>(x, context, nullptr);
  }
  double value_and_gradient(const AgentsRef& x, const CostContext& context,
                            GradientRef grad) const override {
    return evaluate<true>(x, context, &grad);
  }

 private:
  template <bool with_gradient>
  double evaluate(const AgentsRef& x, const CostContext&, GradientRef* grad) const {
    if constexpr (with_gradient) grad->setZero();
    double sum = 0.0;
    // The ordered double sum of eq. (surr_agent_avoidance_cost) visits each pair twice; the
    // weight is symmetric, so we visit i < i' once with factor 2.
    for (Eigen::Index i = 0; i < x.cols(); ++i) {
      const Vec2 agent = x.col(i);
      for (Eigen::Index k = i + 1; k < x.cols(); ++k) {
        Vec2 d_x;
        sum += 2.0 * weighted_gaussian<with_gradient>(agent, x.col(k), spec_.zeta_per_m2,
                                                      spec_.neighbours, &d_x);
        if constexpr (with_gradient) {
          grad->col(i) += 2.0 * d_x;
          grad->col(k) -= 2.0 * d_x;
        }
      }
    }
    return sum;
  }

  BasisSpec spec_;
};

class PayloadAvoidanceBasis final : public BasisFunction {
 public:
  explicit PayloadAvoidanceBasis(const BasisSpec& spec) : spec_(spec) {}
  std::string name() const override { return "payload_avoidance"; }
  double value(const AgentsRef& x, const CostContext& context) const override {
    return evaluate<false>(x, context, nullptr);
  }
  double value_and_gradient(const AgentsRef& x, const CostContext& context,
                            GradientRef grad) const override {
    return evaluate<true>(x, context, &grad);
  }

 private:
  template <bool with_gradient>
  double evaluate(const AgentsRef& x, const CostContext& context, GradientRef* grad) const {
    double sum = 0.0;
    for (Eigen::Index i = 0; i < x.cols(); ++i) {
      Vec2 d_x;
      sum += weighted_gaussian<with_gradient>(x.col(i), context.payload, spec_.zeta_per_m2,
                                              kEveryone, &d_x);
      if constexpr (with_gradient) grad->col(i) = d_x;
    }
    return sum;
  }

  BasisSpec spec_;
};

std::string known_names() {
  std::string text;
  for (const std::string& name : basis_function_names()) text += (text.empty() ? "" : ", ") + name;
  return text;
}

}  // namespace

void BasisSpec::validate() const {
  if (!std::isfinite(zeta_per_m2) || zeta_per_m2 <= 0.0) {
    throw std::invalid_argument("basis '" + name +
                                "': zeta_per_m2 must be a finite value > 0, got " +
                                std::to_string(zeta_per_m2));
  }
  if (!std::isfinite(los_epsilon_m) || los_epsilon_m <= 0.0) {
    throw std::invalid_argument("basis '" + name +
                                "': los_epsilon_m must be a finite length > 0 (it keeps the "
                                "protection basis smooth), got " + std::to_string(los_epsilon_m));
  }
  try {
    neighbours.validate();
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument("basis '" + name + "': " + error.what());
  }
}

const std::vector<std::string>& basis_function_names() {
  static const std::vector<std::string> names{"proximity", "protection", "obstacle",
                                              "agent_avoidance", "payload_avoidance"};
  return names;
}

std::unique_ptr<BasisFunction> make_basis_function(const BasisSpec& spec) {
  const auto& names = basis_function_names();
  if (std::find(names.begin(), names.end(), spec.name) == names.end()) {
    throw std::invalid_argument("unknown basis function '" + spec.name + "'; known: " +
                                known_names());
  }
  spec.validate();
  if (spec.name == "proximity") return std::make_unique<ProximityBasis>();
  if (spec.name == "protection") return std::make_unique<ProtectionBasis>(spec);
  if (spec.name == "obstacle") return std::make_unique<ObstacleBasis>(spec);
  if (spec.name == "agent_avoidance") return std::make_unique<AgentAvoidanceBasis>(spec);
  if (spec.name == "payload_avoidance") return std::make_unique<PayloadAvoidanceBasis>(spec);
  throw std::logic_error("basis function '" + spec.name + "' is registered but has no factory");
}

}  // namespace formbench
