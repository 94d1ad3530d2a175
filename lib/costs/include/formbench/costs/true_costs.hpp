#pragma once
// The true costs of the paper's section "True Costs": value only. The planner must never
// differentiate them; FP-AW only observes their values.
//
// Agents x_j (j = 1..M), threats s_i (T of them), obstacles o_k, payload p:
//   protection, eq. (protection_cost):  c1 = sum_i min_j los(s_i - x_j, p - x_j)   in [-T, T]
//       reported as protection = (c1 + T) / (2 T) in [0, 1] (0 when T = 0), because the tables
//       divide means by the lowest mean and need a cost >= 0; the raw c1 is kept beside it.
//       With no agents the min over an empty set is taken as +1 (the threat is not covered).
//   obstacle, eq. (obstacle_cost):      c2 = sum_k sum_j 1 / max(|o_k - x_j|, d_floor)
//       The floor (the robot radius by default) keeps c2 finite when an agent drives over an
//       obstacle's centre; such pairs (distance < d_floor) are counted as "crossings".
//   violation, eq. (violation_cost):    c3 = sum_i [min_j los(s_i - x_j, p - x_j) > tau_p]
//                                          + sum_k sum_j [|o_k - x_j| < tau_o]
//       i.e. threat i counts once when no agent covers it (all cosines above tau_p), and each
//       agent-obstacle pair closer than tau_o counts once.
// los is the exact cosine (epsilon 0, line_of_sight.hpp), 0 when an agent sits exactly on a
// threat or on the payload.
#include <memory>
#include <string>
#include <vector>

#include "formbench/costs/cost_context.hpp"

namespace formbench {

struct TrueCostConfig {
  /// tau_p, a cosine: a threat with min_j los > tau_p is not covered.
  double protection_threshold_tau_p = -0.5;
  double obstacle_threshold_tau_o_m = 0.2;   ///< agent-obstacle distance below which c3 counts
  double obstacle_distance_floor_m = 0.055;  ///< d_floor of c2 (Robotarium robot radius)
  double los_epsilon_m = 0.0;                ///< smoothing of los in c1 and c3 (0 = exact cosine)
  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

struct TrueCostValues {
  double protection = 0.0;      ///< (c1 + T) / (2T) in [0, 1]; 0 when there are no threats
  double protection_raw = 0.0;  ///< c1 in [-T, T]
  double obstacle = 0.0;        ///< c2 [1/m]
  double violation = 0.0;       ///< c3 (a count, as a double)
  int obstacle_crossings = 0;   ///< agent-obstacle pairs closer than obstacle_distance_floor_m
};

/// All true costs at once (one pass over the pairs; no allocation). agents is 2 x M.
TrueCostValues evaluate_true_costs(const Eigen::Ref<const Eigen::Matrix2Xd>& agents,
                                   const CostContext& context, const TrueCostConfig& config);

/// The value the registry's cost `name` reports, picked from values (protection is the
/// normalised one). Throws std::invalid_argument for an unknown name, listing the known ones.
double true_cost_value(const TrueCostValues& values, const std::string& name);

/// One true cost behind a name, for code that is handed a cost by configuration.
class TrueCost {
 public:
  virtual ~TrueCost() = default;
  virtual std::string name() const = 0;
  virtual double value(const Eigen::Ref<const Eigen::Matrix2Xd>& agents,
                       const CostContext& context) const = 0;
};

/// Registered names in a fixed order: protection, obstacle, violation.
const std::vector<std::string>& true_cost_names();
/// Throws std::invalid_argument for an unknown name (listing the known ones) or a bad config.
std::unique_ptr<TrueCost> make_true_cost(const std::string& name, const TrueCostConfig& config);

}  // namespace formbench
