#pragma once
// The true costs of the paper's section "True Costs": value only. The planner must never
// differentiate them; FP-AW only observes their values. Every true cost is one entry of one
// registry (true_cost_registry()): the trial loop, config validation, the CLI, the tables and the
// traces iterate over it, so a new cost is one definition plus one registration.
//
// Agents x_j (j = 1..M), threats s_i (T of them), obstacles o_k, payload p:
//   protection, eq. (protection_cost):  c1 = sum_i min_j los(s_i - x_j, p - x_j)   in [-T, T]
//       reported as protection = (c1 + T) / (2 T) in [0, 1] (0 when T = 0), because the tables
//       divide means by the lowest mean and need a cost >= 0; the raw c1 is kept beside it as the
//       diagnostic `protection_raw`. With no agents the min over an empty set is +1 (not covered).
//       `protection_normalisation: sum_over_threats` reports (c1 + T) / 2 in [0, T] instead: each
//       threat's (1 + min_j los) / 2 summed, as the printed c1 sums over threats. Within one scene
//       the two differ by the factor T, so relative costs are the same; raw means are not.
//   obstacle, eq. (obstacle_cost):      c2 = sum_k sum_j 1 / max(|o_k - x_j|, d_floor)
//       The floor (the robot radius by default) keeps c2 finite when an agent drives over an
//       obstacle's centre; such pairs (distance < d_floor) are counted as "crossings".
//       Two other readings of the sum are costs of their own (docs/notes/readings.md):
//   obstacle_within_radius: sum over pairs closer than r of 1/max(d, d_floor) - 1/r (far
//       obstacles cost nothing; continuous at r = obstacle_radius_m),
//   obstacle_nearest:       sum_j 1/max(min_k |o_k - x_j|, d_floor) (each agent's nearest).
//   violation, eq. (violation_cost):    c3 = sum_i [min_j los(s_i - x_j, p - x_j) > tau_p]
//                                          + sum_k sum_j [|o_k - x_j| < tau_o]
//       i.e. threat i counts once when no agent covers it (all cosines above tau_p), and each
//       agent-obstacle pair closer than tau_o counts once.
// los is the exact cosine (epsilon 0, line_of_sight.hpp), 0 when an agent sits exactly on a
// threat or on the payload.
#include <span>
#include <string>
#include <vector>

#include "formbench/core/fields.hpp"
#include "formbench/costs/cost_context.hpp"

namespace formbench {

/// How the protection cost puts c1 (in [-T, T]) on a scale >= 0 (docs/calibration.md).
enum class ProtectionNormalisation {
  kMeanOverThreats,  ///< (c1 + T) / (2T): the min-max map of [-T, T] onto [0, 1]
  kSumOverThreats,   ///< (c1 + T) / 2: the sum over threats of (1 + min_j los) / 2, in [0, T]
};
inline std::span<const EnumChoice<ProtectionNormalisation>> enum_choices(ProtectionNormalisation) {
  static constexpr EnumChoice<ProtectionNormalisation> kChoices[] = {
      {ProtectionNormalisation::kMeanOverThreats, "mean_over_threats"},
      {ProtectionNormalisation::kSumOverThreats, "sum_over_threats"}};
  return kChoices;
}

/// The parameters every true cost reads (YAML section `true_cost_parameters` of an experiment).
struct TrueCostConfig {
  /// tau_p, a cosine: a threat with min_j los > tau_p is not covered.
  double protection_threshold_tau_p = -0.5;
  double obstacle_threshold_tau_o_m = 0.2;   ///< agent-obstacle distance below which c3 counts
  double obstacle_distance_floor_m = 0.055;  ///< d_floor of c2 (Robotarium robot radius)
  double los_epsilon_m = 0.0;                ///< smoothing of los in c1 and c3 (0 = exact cosine)
  double obstacle_radius_m = 0.5;  ///< r of obstacle_within_radius
  ProtectionNormalisation protection_normalisation = ProtectionNormalisation::kMeanOverThreats;
  /// Throws FieldError naming the bad key.
  void validate() const { check_fields(*this); }

  /// The field list: YAML keys, ranges, resolved config and defaults (formbench/core/fields.hpp).
  template <class Archive>
  void serialize(Archive& a) {
    a.field("tau_p", protection_threshold_tau_p, ValueRange::between(-1, 1).because("a cosine"));
    a.field("tau_o_m", obstacle_threshold_tau_o_m, kNonNegative);
    a.field("obstacle_distance_floor_m", obstacle_distance_floor_m, kPositive.because("1/d needs a floor"));
    a.field("los_epsilon_m", los_epsilon_m, kNonNegative);
    a.field("obstacle_radius_m", obstacle_radius_m, kPositive);
    a.field("protection_normalisation", protection_normalisation);
  }
};

/// The sums every built-in cost is a function of, computed in one pass over the pairs.
struct TrueCostTerms {
  int threats = 0;
  double protection_raw = 0.0;        ///< c1
  int uncovered_threats = 0;          ///< threats with min_j los > tau_p
  double inverse_distance_sum = 0.0;  ///< c2
  double within_radius_sum = 0.0;     ///< obstacle_within_radius
  double nearest_sum = 0.0;           ///< obstacle_nearest
  int pairs_within_tau_o = 0;         ///< agent-obstacle pairs closer than tau_o
  int obstacle_crossings = 0;         ///< agent-obstacle pairs closer than the distance floor
};

/// The terms for the 2 x M agents' positions. Does not allocate.
TrueCostTerms true_cost_terms(const Eigen::Ref<const Eigen::Matrix2Xd>& agents,
                              const CostContext& context, const TrueCostConfig& config);

/// What a true cost's value function sees: the state and the shared terms of that state.
struct TrueCostInput {
  const Eigen::Ref<const Eigen::Matrix2Xd>& agents;
  const CostContext& context;
  const TrueCostConfig& config;
  const TrueCostTerms& terms;
};

struct TrueCostDefinition {
  std::string name;         ///< key in experiments, run records, tables and traces
  std::string unit;
  std::string description;  ///< one line, with the paper's equation
  std::vector<std::string> parameters;  ///< the TrueCostConfig keys it reads
  /// false: a diagnostic mean reported in run records and traces (it may be negative), not a
  /// cost an experiment can tabulate or a method can observe.
  bool tabulated = true;
  double (*value)(const TrueCostInput& input) = nullptr;
};

/// Every registered cost, built-ins first (protection, protection_raw, obstacle, violation,
/// obstacle_within_radius, obstacle_nearest), then
/// extensions in registration order. The order is that of run records' means and trace columns.
const std::vector<TrueCostDefinition>& true_cost_registry();
/// Adds an extension (call it from a static initialiser). Throws std::invalid_argument on a
/// duplicate or empty name or a missing value function. Returns true so it can initialise a bool.
bool register_true_cost(TrueCostDefinition definition);
/// The names of the tabulated costs, in registry order.
std::vector<std::string> true_cost_names();
/// The registered cost `name`; throws std::invalid_argument for an unknown name, listing the
/// tabulated ones.
const TrueCostDefinition& true_cost(const std::string& name);
/// Index of `name` in true_cost_registry(), or -1.
int true_cost_index(const std::string& name);

/// One cost's value (computes the terms).
double evaluate_true_cost(const TrueCostDefinition& cost,
                          const Eigen::Ref<const Eigen::Matrix2Xd>& agents,
                          const CostContext& context, const TrueCostConfig& config);

/// Every registered cost's value, written into `values` (sized true_cost_registry().size()) in
/// registry order; returns the terms (for the crossing count). Does not allocate.
TrueCostTerms evaluate_true_costs(const Eigen::Ref<const Eigen::Matrix2Xd>& agents,
                                  const CostContext& context, const TrueCostConfig& config,
                                  std::span<double> values);

/// Every registered cost's value by name, for tests and tools (allocates).
struct TrueCostValues {
  std::vector<double> values;  ///< registry order
  TrueCostTerms terms;
  /// Throws std::invalid_argument for an unknown name.
  double at(const std::string& name) const;
};
TrueCostValues evaluate_true_costs(const Eigen::Ref<const Eigen::Matrix2Xd>& agents,
                                   const CostContext& context, const TrueCostConfig& config);

}  // namespace formbench
