#pragma once
// FP-AW and FP (paper Table "Components"): the formation planner (weighted surrogate minimised
// with Adam, eq. formation_planning) driven by the Lyapunov formation controller. FP-AW adapts the
// weights online with Algorithm 1 while observing one true cost; FP keeps weights drawn once per
// trial uniformly on the simplex. No barrier certificate unless configured: avoidance is the
// planner's job.
#include <memory>
#include <optional>

#include "formbench/control/lyapunov_formation_controller.hpp"
#include "formbench/costs/basis_set.hpp"
#include "formbench/costs/true_costs.hpp"
#include "formbench/methods/formation_method.hpp"
#include "formbench/methods/method_parameters.hpp"
#include "formbench/methods/trial_settings.hpp"
#include "formbench/planner/adaptive_weights.hpp"
#include "formbench/planner/formation_planner.hpp"
#include "formbench/scene/scene.hpp"
#include "formbench/sim/barrier_certificate.hpp"

namespace formbench {

class PlanningMethod : public FormationMethod {
 public:
  /// `observed_true_cost` non-empty makes it FP-AW; otherwise FP with `weights`.
  PlanningMethod(const MethodParameters& params, const Scene& scene, const TrialSettings& settings,
                 const std::string& observed_true_cost, Eigen::VectorXd weights, Rng rng);
  void step(const MethodStepInput& input, Eigen::Matrix2Xd& si) override;
  const MethodTraceValues& trace_values() const override { return trace_; }
  nlohmann::json summary() const override;

 private:
  const MethodParameters& params_;
  const Scene& scene_;
  TrialSettings settings_;
  std::string observed_;
  FormationPlanner planner_;
  LyapunovFormationController controller_;
  std::optional<AdaptiveWeights> adaptive_;
  std::optional<BarrierCertificate> certificate_;
  Eigen::VectorXd static_weights_;
  Rng rng_;
  Eigen::Matrix2Xd agents_, look_agents_, u_, plan_, gradients_buffer_, certified_;
  Eigen::VectorXd basis_now_;
  Eigen::MatrixXd gradients_;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
  MethodTraceValues trace_;
  long rank_deficient_steps_ = 0;
  double sigma_min_sum_ = 0.0;
  long plans_ = 0;
};

}  // namespace formbench
