#pragma once
// Basis functions of the surrogate cost, section "Basis Functions of the Surrogate Cost".
// Agents x_i (i = 1..M, the variables), payload p, threats s_j, obstacles o_k:
//   proximity, eq. (surr_proximity_cost):
//       f1 = sum_i |p - x_i|^2
//   protection, eq. (surr_protection_cost):
//       f2 = sum_i sum_{j in N_i} w(|s_j - x_i|) los_eps(s_j - x_i, p - x_i)
//   obstacle, eq. (surr_obstacle_cost):
//       f3 = sum_i sum_{k in N_i} w(|o_k - x_i|) exp(-zeta |o_k - x_i|^2)
//   agent_avoidance, eq. (surr_agent_avoidance_cost):
//       f4 = sum_i sum_{i' != i, i' in N_i} w(|x_i' - x_i|) exp(-zeta |x_i' - x_i|^2)
//   payload_avoidance, eq. (surr_collision_avoidance_cost):
//       f5 = sum_i exp(-zeta |p - x_i|^2)
// w is the neighbour weight (neighbour_weight.hpp; w = 1 for "all"); los_eps is the smoothed
// cosine (line_of_sight.hpp). f4 sums over ordered pairs as printed, so each pair counts twice.
// Every function is C2 in the agents' positions and its gradient is analytic.
#include <memory>
#include <string>
#include <vector>

#include "formbench/core/fields.hpp"
#include "formbench/costs/cost_context.hpp"
#include "formbench/costs/line_of_sight.hpp"
#include "formbench/costs/neighbour_weight.hpp"

namespace formbench {

/// Default decay of the exponential terms [1/m^2]: exp(-25 d^2) has length scale 0.2 m, the
/// paper's tau_o; it is 0.74 at contact (0.11 m), 0.37 at 0.2 m and 0.02 at 0.4 m, and its
/// slope peaks at d = 1/sqrt(2 zeta) = 0.14 m, just outside contact.
inline constexpr double kDefaultZetaPerM2 = 25.0;

/// Registered names in a fixed order: proximity, protection, obstacle, agent_avoidance,
/// payload_avoidance.
const std::vector<std::string>& basis_function_names();

/// How to build one basis function. Fields a function does not use are ignored:
/// zeta_per_m2 by obstacle, agent_avoidance and payload_avoidance; los_epsilon_m by protection;
/// neighbours by protection (threats), obstacle (obstacles) and agent_avoidance (other agents).
struct BasisSpec {
  std::string name;
  double zeta_per_m2 = kDefaultZetaPerM2;
  double los_epsilon_m = kDefaultLosEpsilonM;
  NeighbourSpec neighbours;
  /// Throws std::invalid_argument naming the bad field (the name is checked by the factory).
  void validate() const;
  template <class Archive>
  void serialize(Archive& a) {
    a.field("name", name, basis_function_names());
    a.field("zeta_per_m2", zeta_per_m2);
    a.field("los_epsilon_m", los_epsilon_m);
    a.field("neighbours", neighbours);
  }
};

class BasisFunction {
 public:
  virtual ~BasisFunction() = default;
  virtual std::string name() const = 0;
  /// f(x) for the 2 x M agents' positions x [m]. Does not allocate.
  virtual double value(const Eigen::Ref<const Eigen::Matrix2Xd>& x,
                       const CostContext& context) const = 0;
  /// f(x), and df/dx written into grad (2 x M, sized by the caller; overwritten, not added to).
  /// Does not allocate.
  virtual double value_and_gradient(const Eigen::Ref<const Eigen::Matrix2Xd>& x,
                                    const CostContext& context,
                                    Eigen::Ref<Eigen::Matrix2Xd> grad) const = 0;
};

/// Throws std::invalid_argument for an unknown name (listing the known ones) or a bad spec.
std::unique_ptr<BasisFunction> make_basis_function(const BasisSpec& spec);

}  // namespace formbench
