#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "formbench/core/join.hpp"
#include "formbench/core/registry.hpp"
#include "formbench/costs/basis_function.hpp"
#include "formbench/costs/gaussian_sums.hpp"
#include "formbench/costs/neighbour_selection.hpp"

namespace formbench {
namespace {

// Each function is written once as evaluate<with_gradient>, so value() and
// value_and_gradient() cannot drift apart; value() skips the gradient work.
using AgentsRef = Eigen::Ref<const Eigen::Matrix2Xd>;
using GradientRef = Eigen::Ref<Eigen::Matrix2Xd>;

// The payload is a single entity, always a neighbour.
constexpr NeighbourSpec kEveryone{};

// w(|x - q|) exp(-zeta |x - q|^2) and, when asked, its gradient with respect to x. Always
// inlined: the planner calls it for every pair in every Adam iteration (the call was ~7% of
// an FP-AW step under perf); inlining does not change a bit of the result.
template <bool with_gradient>
[[gnu::always_inline]] inline double weighted_gaussian(const Vec2& x, const Vec2& q, double zeta,
                                                       const NeighbourSpec& neighbours, Vec2* d_x) {
  const Vec2 r = x - q;
  const double d2 = r.squaredNorm();
  if (neighbours.kind != NeighbourKind::within_radius) {
    // w = 1 and w' = 0 for every other kind: the same numbers as below without the distance.
    const double e = std::exp(-zeta * d2);
    if constexpr (with_gradient) *d_x = (-2.0 * zeta * e) * r;
    return e;
  }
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

// The neighbour sets of a basis whose kind is chosen per plan (assigned, nearest): the selection
// and the buffer its cost matrix is built in. Empty for the other kinds.
class PlannedNeighbours {
 public:
  explicit PlannedNeighbours(const BasisSpec& spec) : basis_(spec.name), kind_(spec.neighbours.kind) {
    if (chosen_per_plan(kind_)) selection_.emplace(spec.neighbours);
  }
  bool active() const { return selection_.has_value(); }
  // The cost matrix to fill (M x E), sized here.
  Eigen::MatrixXd& cost(Eigen::Index agents, Eigen::Index entities) {
    cost_.resize(agents, entities);
    return cost_;
  }
  void choose() { selection_->update(cost_); }
  // The pairs, after checking they were chosen for this many agents and entities.
  std::span<const NeighbourPair> pairs(Eigen::Index agents, Eigen::Index entities) const {
    if (!selection_->ready()) {
      throw std::logic_error("basis '" + basis_ + "' with neighbours '" +
                             to_string(kind_) + "' was evaluated before prepare()");
    }
    if (selection_->agents() != agents || selection_->entities() != entities) {
      throw std::logic_error("basis '" + basis_ + "' was prepared for " +
                             std::to_string(selection_->agents()) + " agents and " +
                             std::to_string(selection_->entities()) +
                             " entities but evaluated with " + std::to_string(agents) + " and " +
                             std::to_string(entities));
    }
    return selection_->pairs();
  }
  // Sum over the chosen (agent, entity) pairs of term(x_agent, entity, &g); when with_gradient,
  // g (zero before the term adds to or sets it) goes into the agent's column of grad, zeroed first.
  template <bool with_gradient, class Term>
  double sum_over_pairs(const AgentsRef& x, std::span<const Vec2> entities, GradientRef* grad, Term term) const {
    if constexpr (with_gradient) grad->setZero();
    double sum = 0.0;
    for (const NeighbourPair& pair : pairs(x.cols(), static_cast<Eigen::Index>(entities.size()))) {
      Vec2 g = Vec2::Zero();
      sum += term(x.col(pair.agent), entities[static_cast<size_t>(pair.entity)], &g);
      if constexpr (with_gradient) grad->col(pair.agent) += g;
    }
    return sum;
  }

 private:
  std::string basis_;  ///< for the messages (not name(), a virtual call building a string per use)
  NeighbourKind kind_;
  std::optional<NeighbourSelection> selection_;
  Eigen::MatrixXd cost_;
};

// Whether a Gaussian basis with these neighbours sums with GaussianSums for this many agents.
bool sums_in_lanes(const NeighbourSpec& neighbours, Eigen::Index agents) {
  return neighbours.kind == NeighbourKind::all && agents >= kGaussianLanesMinAgents;
}

// Distances |q_j - x_i| into cost (M x E) of agent i and entity j.
template <typename Entity>
void fill_distances(const AgentsRef& x, Entity entity, Eigen::Index entities,
                    Eigen::MatrixXd& cost) {
  for (Eigen::Index j = 0; j < entities; ++j)
    for (Eigen::Index i = 0; i < x.cols(); ++i) cost(i, j) = (entity(j) - x.col(i)).norm();
}

/// value() and value_and_gradient() of a basis whose Derived::evaluate<with_gradient>(x, context,
/// grad) computes f (and, when asked, its gradient) in one pass: one body for both.
template <class Derived>
class EvaluatedBasis : public BasisFunction {
 public:
  double value(const AgentsRef& x, const CostContext& context) const final {
    return static_cast<const Derived*>(this)->template evaluate<false>(x, context, nullptr);
  }
  double value_and_gradient(const AgentsRef& x, const CostContext& context, GradientRef grad) const final {
    return static_cast<const Derived*>(this)->template evaluate<true>(x, context, &grad);
  }
};

class ProximityBasis final : public EvaluatedBasis<ProximityBasis> {
  friend EvaluatedBasis<ProximityBasis>;

 public:
  explicit ProximityBasis(const BasisSpec&) {}
  std::string name() const override { return "proximity"; }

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

class ProtectionBasis final : public EvaluatedBasis<ProtectionBasis> {
  friend EvaluatedBasis<ProtectionBasis>;

 public:
  explicit ProtectionBasis(const BasisSpec& spec)
      : spec_(spec), planned_(spec), weighted_(spec.neighbours.kind == NeighbourKind::within_radius) {}
  std::string name() const override { return "protection"; }
  void prepare(const AgentsRef& x, const CostContext& context) override {
    if (!planned_.active()) return;
    const auto threats = context.threat_positions();
    const auto entities = static_cast<Eigen::Index>(threats.size());
    Eigen::MatrixXd& cost = planned_.cost(x.cols(), entities);
    if (spec_.neighbours.kind == NeighbourKind::nearest) {
      fill_distances(x, [&](Eigen::Index j) { return threats[static_cast<size_t>(j)]; }, entities,
                     cost);
    } else {
      // assigned: 1 + los in [0, 2], the agent's own term of f2 shifted to be >= 0, so the
      // assignment picks, threat by threat, the agent that covers it best (as c1's min does).
      for (Eigen::Index j = 0; j < entities; ++j) {
        const Vec2& threat = threats[static_cast<size_t>(j)];
        for (Eigen::Index i = 0; i < x.cols(); ++i) {
          const Vec2 agent = x.col(i);
          const double los =
              line_of_sight(threat - agent, context.payload - agent, spec_.los_epsilon_m);
          cost(i, j) = std::max(0.0, 1.0 + los);
        }
      }
    }
    planned_.choose();
  }

 private:
  // los_eps(s - x, p - x) and, when asked, its gradient with respect to x added to *g.
  template <bool with_gradient>
  double term(const Vec2& agent, const Vec2& threat, const Vec2& payload, Vec2* g) const {
    const Vec2 to_threat = threat - agent;
    const Vec2 to_payload = payload - agent;
    if constexpr (with_gradient) {
      Vec2 d_a, d_b;
      const double los =
          line_of_sight_with_gradient(to_threat, to_payload, spec_.los_epsilon_m, d_a, d_b);
      // Both arguments are (entity - agent), so d/dx = -(d/da + d/db).
      *g -= d_a + d_b;
      return los;
    } else {
      return line_of_sight(to_threat, to_payload, spec_.los_epsilon_m);
    }
  }

  template <bool with_gradient>
  double evaluate(const AgentsRef& x, const CostContext& context, GradientRef* grad) const {
    if (planned_.active())
      return planned_.sum_over_pairs<with_gradient>(
          x, context.threat_positions(), grad, [&](const Vec2& agent, const Vec2& threat, Vec2* g) {
            return term<with_gradient>(agent, threat, context.payload, g);
          });
    double sum = 0.0;
    for (Eigen::Index i = 0; i < x.cols(); ++i) {
      const Vec2 agent = x.col(i);
      const Vec2 to_payload = context.payload - agent;
      Vec2 g_i = Vec2::Zero();
      for (const Vec2& threat : context.threat_positions()) {
        const Vec2 to_threat = threat - agent;
        if (!weighted_) {  // w = 1, w' = 0: the same numbers as below without the distance
          if constexpr (with_gradient) {
            Vec2 d_a, d_b;
            sum += line_of_sight_with_gradient(to_threat, to_payload, spec_.los_epsilon_m, d_a, d_b);
            g_i -= d_a + d_b;
          } else {
            sum += line_of_sight(to_threat, to_payload, spec_.los_epsilon_m);
          }
          continue;
        }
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
  PlannedNeighbours planned_;
  bool weighted_;  ///< neighbours within_radius: a distance weight w(|s - x|) on each term
};

// Extension beyond the paper (docs/notes/readings.md): per threat, a smooth min over the agents.
class ProtectionSoftminBasis final : public EvaluatedBasis<ProtectionSoftminBasis> {
  friend EvaluatedBasis<ProtectionSoftminBasis>;

 public:
  explicit ProtectionSoftminBasis(const BasisSpec& spec) : spec_(spec) {}
  std::string name() const override { return "protection_softmin"; }

 private:
  template <bool with_gradient>
  double evaluate(const AgentsRef& x, const CostContext& context, GradientRef* grad) const {
    if constexpr (with_gradient) grad->setZero();
    const double t = spec_.temperature;
    double sum = 0.0;
    for (const Vec2& threat : context.threat_positions()) {
      if (x.cols() == 0) {
        sum += 1.0;  // as c1: a threat no agent can cover
        continue;
      }
      // softmin = l_min - T log S, S = sum_i e^{-(l_i - l_min)/T} in [1, M]: shifting by the
      // min keeps every exponent <= 0. d softmin / d l_i = e^{-(l_i - l_min)/T} / S.
      double lowest = std::numeric_limits<double>::infinity();
      for (Eigen::Index i = 0; i < x.cols(); ++i) lowest = std::min(lowest, los_at(x, i, threat, context));
      double total = 0.0;
      for (Eigen::Index i = 0; i < x.cols(); ++i)
        total += std::exp(-(los_at(x, i, threat, context) - lowest) / t);
      sum += lowest - t * std::log(total);
      if constexpr (with_gradient) {
        for (Eigen::Index i = 0; i < x.cols(); ++i) {
          const Vec2 agent = x.col(i);
          Vec2 d_a, d_b;
          const double los = line_of_sight_with_gradient(threat - agent, context.payload - agent,
                                                         spec_.los_epsilon_m, d_a, d_b);
          const double share = std::exp(-(los - lowest) / t) / total;
          grad->col(i) -= share * (d_a + d_b);
        }
      }
    }
    return sum;
  }

  double los_at(const AgentsRef& x, Eigen::Index i, const Vec2& threat,
                const CostContext& context) const {
    const Vec2 agent = x.col(i);
    return line_of_sight(threat - agent, context.payload - agent, spec_.los_epsilon_m);
  }

  BasisSpec spec_;
};

class ObstacleBasis final : public EvaluatedBasis<ObstacleBasis> {
  friend EvaluatedBasis<ObstacleBasis>;

 public:
  explicit ObstacleBasis(const BasisSpec& spec) : spec_(spec), planned_(spec) {}
  std::string name() const override { return "obstacle"; }
  void prepare(const AgentsRef& x, const CostContext& context) override {
    if (!planned_.active()) return;
    // assigned and nearest both choose by distance: each obstacle is watched by the agents
    // closest to it.
    const auto obstacles = context.obstacle_positions();
    const auto entities = static_cast<Eigen::Index>(obstacles.size());
    fill_distances(x, [&](Eigen::Index k) { return obstacles[static_cast<size_t>(k)]; }, entities,
                   planned_.cost(x.cols(), entities));
    planned_.choose();
  }

 private:
  template <bool with_gradient>
  double evaluate(const AgentsRef& x, const CostContext& context, GradientRef* grad) const {
    if (planned_.active())
      return planned_.sum_over_pairs<with_gradient>(
          x, context.obstacle_positions(), grad, [&](const Vec2& agent, const Vec2& obstacle, Vec2* d_x) {
            return weighted_gaussian<with_gradient>(agent, obstacle, spec_.zeta_per_m2, kEveryone, d_x);
          });
    if (sums_in_lanes(spec_.neighbours, x.cols()))
      return sums_.agent_entities(x, context.obstacle_positions(), spec_.zeta_per_m2, grad);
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
  PlannedNeighbours planned_;
  mutable GaussianSums sums_;  ///< scratch of the lane sums; a basis serves one trial at a time
};

class AgentAvoidanceBasis final : public EvaluatedBasis<AgentAvoidanceBasis> {
  friend EvaluatedBasis<AgentAvoidanceBasis>;

 public:
  explicit AgentAvoidanceBasis(const BasisSpec& spec) : spec_(spec), planned_(spec) {}
  std::string name() const override { return "agent_avoidance"; }
  void prepare(const AgentsRef& x, const CostContext&) override {
    if (!planned_.active()) return;
    // The entities are the agents themselves, chosen by distance; an agent is never its own
    // neighbour.
    Eigen::MatrixXd& cost = planned_.cost(x.cols(), x.cols());
    fill_distances(x, [&](Eigen::Index k) { return Vec2(x.col(k)); }, x.cols(), cost);
    cost.diagonal().setConstant(std::numeric_limits<double>::infinity());
    planned_.choose();
  }

 private:
  template <bool with_gradient>
  double evaluate(const AgentsRef& x, const CostContext&, GradientRef* grad) const {
    // The ordered double sum of eq. (surr_agent_avoidance_cost) visits each pair twice; the
    // weight is symmetric, so we visit i < i' once with factor 2.
    if (!planned_.active() && sums_in_lanes(spec_.neighbours, x.cols()))
      return sums_.agent_pairs(x, spec_.zeta_per_m2, 2.0, grad);
    if constexpr (with_gradient) grad->setZero();
    double sum = 0.0;
    if (planned_.active()) {
      // The chosen ordered pairs (i, i'), each once; a term depends on both agents.
      for (const NeighbourPair& pair : planned_.pairs(x.cols(), x.cols())) {
        Vec2 d_x;
        sum += weighted_gaussian<with_gradient>(x.col(pair.agent), x.col(pair.entity),
                                                spec_.zeta_per_m2, kEveryone, &d_x);
        if constexpr (with_gradient) {
          grad->col(pair.agent) += d_x;
          grad->col(pair.entity) -= d_x;
        }
      }
      return sum;
    }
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
  PlannedNeighbours planned_;
  mutable GaussianSums sums_;
};

class PayloadAvoidanceBasis final : public EvaluatedBasis<PayloadAvoidanceBasis> {
  friend EvaluatedBasis<PayloadAvoidanceBasis>;

 public:
  explicit PayloadAvoidanceBasis(const BasisSpec& spec) : spec_(spec) {}
  std::string name() const override { return "payload_avoidance"; }

 private:
  template <bool with_gradient>
  double evaluate(const AgentsRef& x, const CostContext& context, GradientRef* grad) const {
    if (sums_in_lanes(kEveryone, x.cols()))
      return sums_.agent_entities(x, std::span<const Vec2>(&context.payload, 1), spec_.zeta_per_m2, grad);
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
  mutable GaussianSums sums_;
};

void check_softmin(const BasisSpec& spec) {
  if (spec.neighbours.kind != NeighbourKind::all)
    throw FieldError(std::vector<std::string>{"neighbours.kind", "name"},
                     "name " + spec.name + " takes neighbours.kind all (it takes a smooth min over every agent "
                     "for every threat), got " + std::string(to_string(spec.neighbours.kind)));
}

template <class Basis>
std::unique_ptr<BasisFunction> make_basis(const BasisSpec& spec) {
  return std::make_unique<Basis>(spec);
}

std::vector<BasisDefinition>& basis_entries() {
  static std::vector<BasisDefinition> entries{
      {"proximity", "f1 = sum_i |p - x_i|^2, eq. (surr_proximity_cost)", true, {}, nullptr, &make_basis<ProximityBasis>},
      {"protection", "f2 = sum_i sum_{j in N_i} w los_eps(s_j - x_i, p - x_i), eq. (surr_protection_cost)", true,
       {}, nullptr, &make_basis<ProtectionBasis>},
      {"obstacle", "f3 = sum_i sum_{k in N_i} w exp(-zeta |o_k - x_i|^2), eq. (surr_obstacle_cost)", true, {},
       nullptr, &make_basis<ObstacleBasis>},
      {"agent_avoidance", "f4 = sum_i sum_{i' in N_i} w exp(-zeta |x_i' - x_i|^2), eq. (surr_agent_avoidance_cost)",
       true, {}, nullptr, &make_basis<AgentAvoidanceBasis>},
      {"payload_avoidance", "f5 = sum_i exp(-zeta |p - x_i|^2), eq. (surr_collision_avoidance_cost)", true, {},
       nullptr, &make_basis<PayloadAvoidanceBasis>},
      {"protection_softmin", "sum_j softmin_T over agents of los_eps, -> c1 of eq. (protection_cost) as T -> 0 "
       "(an extension, docs/notes/readings.md)", false, {"temperature"}, &check_softmin,
       &make_basis<ProtectionSoftminBasis>},
  };
  return entries;
}

}  // namespace

void BasisSpec::validate() const {
  check_fields(*this);
  if (const BasisDefinition* definition = find_basis_function(name); definition && definition->check)
    definition->check(*this);
}

const std::vector<BasisDefinition>& basis_registry() { return basis_entries(); }

bool register_basis_function(BasisDefinition definition) {
  add_entry(basis_entries(), &BasisDefinition::name, std::move(definition), "basis function", &BasisDefinition::make,
            "make");
  return true;
}

const BasisDefinition* find_basis_function(const std::string& name) {
  return find_entry(basis_entries(), &BasisDefinition::name, name);
}

std::vector<std::string> basis_function_names() { return entry_names(basis_entries(), &BasisDefinition::name); }

std::vector<std::string> paper_basis_function_names() {
  return entry_names(basis_entries(), &BasisDefinition::name, [](const BasisDefinition& d) { return d.in_paper; });
}

bool basis_takes_key(const std::string& name, const std::string& key) {
  const BasisDefinition* d = find_basis_function(name);
  return d && std::find(d->own_keys.begin(), d->own_keys.end(), key) != d->own_keys.end();
}

std::unique_ptr<BasisFunction> make_basis_function(const BasisSpec& spec) {
  const BasisDefinition* definition = find_basis_function(spec.name);
  if (!definition) {
    throw std::invalid_argument("unknown basis function '" + spec.name + "'; known: " + join(basis_function_names()));
  }
  spec.validate();
  return definition->make(spec);
}

}  // namespace formbench
