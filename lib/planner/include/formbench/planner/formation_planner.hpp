#pragma once
// Formation planner, eq. (formation_planning):
//     x_hat* = argmin_x  sum_i alpha_i f_i(x)    over the agents' positions x (2 x M),
// minimised with Adam (adam.hpp) from the agents' current positions or the previous plan, for
// `iterations` steps or until `patience` steps in a row move less than `tolerance_m`, each
// iterate projected onto the arena shrunk by a margin (a box, so the projection is a clamp of
// each coordinate). The gradient of the surrogate is A alpha with A the basis set's 2M x N
// gradient matrix (basis_set.hpp). Adam is not monotone, so the plan returned is the iterate
// with the lowest surrogate among all visited (the start point included): a call never returns
// a formation worse, by its own surrogate, than where it started. Neighbour sets chosen per plan
// (neighbours "assigned", "nearest") are fixed from the agents' current positions before
// Adam's first iteration and held during all of them, so the surrogate Adam descends is smooth.
#include "formbench/costs/basis_set.hpp"
#include "formbench/planner/adam.hpp"
#include "formbench/scene/scene.hpp"

namespace formbench {

struct FormationPlannerConfig {
  AdamConfig adam;
  /// Planned positions stay this far inside the arena walls [m]: the Robotarium robot radius
  /// (0.055 m) plus room for the controller's overshoot, so a robot tracking the plan keeps
  /// its centre inside the arena.
  double arena_margin_m = 0.1;
  /// Throws FieldError naming the bad key.
  void validate() const { check_fields(*this); }
  /// The keys, written flat in a method's `planner` section (PlannerSettings).
  template <class Archive>
  void serialize(Archive& a) {
    a.field("adam", adam);
    a.field("arena_margin_m", arena_margin_m, kNonNegative);
  }
};

struct FormationPlan {
  Eigen::Matrix2Xd positions;    ///< planned agents' positions, 2 x M [m]
  double surrogate = 0.0;        ///< alpha^T f(positions)
  Eigen::VectorXd basis_values;  ///< f(positions), N values in the basis set's order
  Eigen::MatrixXd basis_gradients;  ///< A at positions, 2M x N (basis_set.hpp's layout)
  int best_iteration = 0;        ///< Adam iteration of the returned iterate (0 = start point)
  int iterations = 0;            ///< Adam steps taken (the cap, or fewer when converged)
};

class FormationPlanner {
 public:
  /// Throws std::invalid_argument for a bad config, num_agents < 1, or a margin that leaves no
  /// room in the arena.
  FormationPlanner(const FormationPlannerConfig& config, BasisSet basis, const Arena& arena,
                   int num_agents);

  /// Fix the basis set's per-plan neighbour sets from the agents' positions (BasisSet::prepare).
  /// plan() does this itself; a caller who evaluates f(agents) before planning (Algorithm 1's
  /// c_t) calls it first so both use the same sets. Repeating it with the same positions
  /// changes nothing.
  void prepare(const Eigen::Ref<const Eigen::Matrix2Xd>& agents, const CostContext& context) {
    basis_.prepare(agents, context);
  }

  /// Plans from the agents' positions (2 x M) with weights alpha (N values, >= 0, finite):
  /// prepare(agents, context), then Adam. Does not allocate (with per-plan neighbour sets, after
  /// the first call); the result lives until the next call. Throws std::invalid_argument
  /// when the sizes do not match or a weight is negative or not finite.
  const FormationPlan& plan(const Eigen::Ref<const Eigen::Matrix2Xd>& agents,
                            const CostContext& context,
                            const Eigen::Ref<const Eigen::VectorXd>& weights);

  /// Forget the previous plan: the next call starts from the agents' positions.
  void reset() { has_previous_plan_ = false; }
  /// Make the next call start as `other`'s next call would: its previous plan, the payload it
  /// was made at and Adam's moments (the convergence probe plans from the same start).
  void start_like(const FormationPlanner& other);
  const Eigen::Matrix2Xd& previous_plan() const { return previous_plan_; }
  /// The result of the last plan() call (meaningful once one was made).
  const FormationPlan& last_plan() const { return plan_; }
  bool has_previous_plan() const { return has_previous_plan_; }
  const BasisSet& basis() const { return basis_; }
  const FormationPlannerConfig& config() const { return config_; }
  int num_agents() const { return num_agents_; }

 private:
  void project_into_arena(Eigen::Ref<Eigen::VectorXd> x) const;

  FormationPlannerConfig config_;
  BasisSet basis_;
  Arena arena_;
  int num_agents_;
  Adam adam_;
  // Buffers sized once: x and the gradient as 2M vectors (the column-major layout of 2 x M).
  Eigen::VectorXd x_;
  Eigen::VectorXd gradient_;
  Eigen::VectorXd values_;
  Eigen::MatrixXd basis_gradients_;
  Eigen::Matrix2Xd previous_plan_;
  Vec2 previous_payload_ = Vec2::Zero();  ///< context.payload when previous_plan_ was made
  bool has_previous_plan_ = false;
  FormationPlan plan_;
};

}  // namespace formbench
