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
// and one extension beyond the paper (docs/notes/readings.md), not among its five:
//   protection_softmin:
//       f2s = sum_j softmin_T_i los_eps(s_j - x_i, p - x_i),  softmin_T(l) = -T log sum_i e^(-l_i/T)
//       with min_i l_i - T log M <= softmin_T(l) <= min_i l_i, so f2s -> c1 of eq.
//       (protection_cost) as T -> 0 (with los_eps for los); +1 per threat when there are no agents.
// w is the neighbour weight (neighbour_weight.hpp; w = 1 for "all"); los_eps is the smoothed
// cosine (line_of_sight.hpp). f4 sums over ordered pairs as printed, so each pair counts twice
// under "all"; under "assigned" and "nearest" it sums over the chosen ordered pairs.
// With neighbours "assigned" or "nearest", N_i is chosen by prepare() from the positions before a
// plan and held fixed until the next prepare() (neighbour_selection.hpp); f is then a smooth
// function of x for fixed N_i, and its gradient is that function's.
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

/// Default temperature of protection_softmin (cosine units): the smooth min is at most
/// T log M = 0.07 below the exact min for M = 4 agents, and it weighs an agent whose cosine is
/// 0.1 worse than the best one by e^-2 = 0.14.
inline constexpr double kDefaultSoftminTemperature = 0.05;

/// The registered basis functions' names, in registry order (basis_registry() below).
std::vector<std::string> basis_function_names();
/// The paper's five, in its order (the entries with in_paper).
std::vector<std::string> paper_basis_function_names();
/// Whether the registered basis function `name` reads the BasisSpec key `key` of those only some
/// functions take (BasisDefinition::own_keys); false for an unknown name.
bool basis_takes_key(const std::string& name, const std::string& key);

/// How to build one basis function. Fields a function does not use are ignored:
/// zeta_per_m2 by obstacle, agent_avoidance and payload_avoidance; los_epsilon_m by protection
/// and protection_softmin; neighbours by protection (threats), obstacle (obstacles) and
/// agent_avoidance (other agents); temperature by protection_softmin.
struct BasisSpec {
  std::string name;
  double zeta_per_m2 = kDefaultZetaPerM2;
  double los_epsilon_m = kDefaultLosEpsilonM;
  NeighbourSpec neighbours;
  double temperature = kDefaultSoftminTemperature;  ///< T of protection_softmin
  /// Throws FieldError naming the bad key (the name is checked by the factory), with the
  /// registered function's own check (protection_softmin: neighbours.kind must stay "all").
  void validate() const;
  template <class Archive>
  void serialize(Archive& a) {
    a.field("name", name, basis_function_names());
    a.field("zeta_per_m2", zeta_per_m2, kPositive);
    a.field("los_epsilon_m", los_epsilon_m, kPositive.because("it keeps the protection basis smooth"));
    a.field("neighbours", neighbours);
    // Only where it applies (a key of another basis is an unknown key), default included.
    if (basis_takes_key(name, "temperature")) a.field("temperature", temperature, kPositive);
  }
};

class BasisFunction {
 public:
  virtual ~BasisFunction() = default;
  virtual std::string name() const = 0;
  /// Before a plan: fix the neighbour sets from the agents' current positions x (2 x M) for the
  /// evaluations that follow. A no-op unless the neighbours are "assigned" or "nearest"; those
  /// throw std::logic_error when evaluated before the first prepare() or on a different number of
  /// agents or entities. Calling it twice with the same x changes nothing. Allocates only when
  /// the number of agents or entities grows.
  virtual void prepare(const Eigen::Ref<const Eigen::Matrix2Xd>& /*x*/,
                       const CostContext& /*context*/) {}
  /// f(x) for the 2 x M agents' positions x [m]. Does not allocate, except when a Gaussian basis
  /// sees a team of kGaussianLanesMinAgents or more that is larger than every earlier one (its
  /// lane scratch, gaussian_sums.hpp). Not safe to call concurrently on one object: the Gaussian
  /// bases write that scratch (each trial builds its own bases).
  virtual double value(const Eigen::Ref<const Eigen::Matrix2Xd>& x,
                       const CostContext& context) const = 0;
  /// f(x), and df/dx written into grad (2 x M, sized by the caller; overwritten, not added to).
  /// Allocates as value() does.
  virtual double value_and_gradient(const Eigen::Ref<const Eigen::Matrix2Xd>& x,
                                    const CostContext& context,
                                    Eigen::Ref<Eigen::Matrix2Xd> grad) const = 0;
};

/// One entry of the basis registry: everything name-specific about a basis function.
struct BasisDefinition {
  std::string name;         ///< `name:` of a basis entry in a method config
  std::string description;  ///< one line, with the paper's equation
  bool in_paper = true;     ///< one of the paper's five (paper_basis_function_names())
  /// BasisSpec keys that only this function reads (read only for it, an unknown key elsewhere).
  std::vector<std::string> own_keys;
  /// Checks of a spec beyond BasisSpec::validate() that only this function needs (nullptr: none).
  /// Throws std::invalid_argument naming the field.
  void (*check)(const BasisSpec& spec) = nullptr;
  /// Builds the function from a validated spec.
  std::unique_ptr<BasisFunction> (*make)(const BasisSpec& spec) = nullptr;
};

/// Every registered basis function, built-ins first (proximity, protection, obstacle,
/// agent_avoidance, payload_avoidance, protection_softmin), then extensions in registration order.
const std::vector<BasisDefinition>& basis_registry();
/// Adds an extension (call it from a static initialiser). Throws std::invalid_argument on a
/// duplicate or empty name or a missing make function. Returns true so it can initialise a bool.
bool register_basis_function(BasisDefinition definition);
/// The entry of `name`, or nullptr.
const BasisDefinition* find_basis_function(const std::string& name);
/// Throws std::invalid_argument for an unknown name (listing the known ones) or a bad spec.
std::unique_ptr<BasisFunction> make_basis_function(const BasisSpec& spec);

}  // namespace formbench
