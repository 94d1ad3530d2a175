#pragma once
// FP-AW and FP (paper Table "Components"): the formation planner (weighted surrogate minimised
// with Adam, eq. formation_planning) driven by the Lyapunov formation controller. FP-AW adapts the
// weights online with Algorithm 1 while observing one true cost; FP keeps weights drawn once per
// trial uniformly on the simplex. No barrier certificate unless configured: avoidance is the
// planner's job.
#include <optional>

#include "certificate_stage.hpp"
#include "formbench/control/lyapunov_formation_controller.hpp"
#include "formbench/costs/basis_set.hpp"
#include "formbench/costs/true_costs.hpp"
#include "formbench/methods/formation_method.hpp"
#include "formbench/methods/planning_parameters.hpp"
#include "formbench/methods/trial_settings.hpp"
#include "formbench/planner/adaptive_weights.hpp"
#include "formbench/planner/formation_planner.hpp"
#include "formbench/scene/scene.hpp"

namespace formbench {

class PlanningMethod : public FormationMethod {
 public:
  /// `observed` non-null makes it FP-AW (adapting `weights` while observing that true cost);
  /// otherwise FP with the static `weights`.
  PlanningMethod(const PlanningParameters& params, const Scene& scene, const TrialSettings& settings,
                 const TrueCostDefinition* observed, Eigen::VectorXd weights, Rng rng);
  void step(const MethodStepInput& input, Eigen::Matrix2Xd& si) override;
  const Eigen::Matrix2Xd& desired() const override { return plan_; }
  std::vector<std::string> trace_columns() const override;
  void trace_values(std::span<double> out) const override;
  std::unique_ptr<MethodSummary> summary() const override;

 private:
  const PlanningParameters& params_;
  const Scene& scene_;
  const TrialSettings& settings_;
  const TrueCostDefinition* observed_;
  FormationPlanner planner_;
  std::optional<FormationPlanner> probe_;  ///< the reference planner of convergence_probe_iterations
  LyapunovFormationController controller_;
  std::optional<AdaptiveWeights> adaptive_;
  CertificateStage certificate_;
  Eigen::VectorXd static_weights_;
  Rng rng_;
  Eigen::Matrix2Xd agents_, look_agents_, u_, plan_;
  Eigen::VectorXd basis_now_;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
  // The last plan's values, for traces and the summary.
  Eigen::VectorXd weights_, basis_at_plan_;
  double surrogate_ = NAN, sigma_min_ = NAN, observed_value_ = NAN;
  long rank_deficient_steps_ = 0;
  double sigma_min_sum_ = 0.0;
  long plans_ = 0;
  // Adam steps per plan: the last plan's, and how many plans took each count (for mean and p95).
  int adam_iterations_ = 0;
  std::vector<long> adam_iteration_counts_;
  double probe_distance_m_ = NAN, probe_surrogate_gap_ = NAN;
};

}  // namespace formbench
