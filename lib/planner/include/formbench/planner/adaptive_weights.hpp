#pragma once
// AdaptiveWeights: Algorithm 1 of the paper ("Formation Planning with Adaptive Weights"), the
// parts around the planning step:
//
//   line 1   if a_t and |c*_t - c*_{t-1}| > tau_c and ||x_t - x_{t-1}|| > tau_x:
//   line 2     R, p, y <- rank-one updates with forgetting w_t          (eqs. grammian_update..)
//   line 3     alpha_hat <- simplex-constrained weighted least squares   (eq. adaptive_weights)
//   line 4     i <- i + 1
//   line 5     if i > N and residual(alpha_hat) < tau_e: alpha <- alpha_hat
//   line 9   x_plan <- argmin alpha^T f(x)            (done by the caller: FormationPlanner)
//   line 10  c_{t+1} <- alpha^T f(x_plan);  line 11: c*_{t+1} observed
//   line 12  if c*_{t+1} >= c*_t and c_{t+1} <= c_t:  w <- U(l_w, u_w), tau_x <- U(l, u), a <- true
//            else a <- false
//
// Line 11 does not say where c*_{t+1} is observed (docs/notes/readings.md); `validation` picks:
//   plan:       c* at the planned formation x_plan, decided in validate() (the default);
//   next_state: c* at the agents' state at the next planning step. validate() then only stores
//               (c*_t, c_t, c_{t+1}); the next observe(), whose true cost is that c*_{t+1},
//               first completes lines 12-17 (a_{t+1}, and the redraw from the rng given to
//               validate()) and then runs lines 1-7 with the new a.
//
// Choices where the paper is loose (docs/deviations.md): d_c and d_x are absolute differences
// with the previous step; the residual gate compares the weighted *mean* squared residual
// (residual / sum of sample weights) so tau_e does not depend on the forgetting horizon; the
// scaled and affine fits are offered besides the printed simplex fit; a_0 = true.
#include <Eigen/Dense>
#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "formbench/core/random.hpp"
#include "formbench/planner/rank_one_statistics.hpp"
#include "formbench/planner/weight_fit.hpp"

namespace formbench {

/// Where Algorithm 1's line 11 observes c*_{t+1} (see above).
enum class ValidationPoint { kPlan, kNextState };
inline std::span<const EnumChoice<ValidationPoint>> enum_choices(ValidationPoint) {
  static constexpr EnumChoice<ValidationPoint> kChoices[] = {{ValidationPoint::kPlan, "plan"},
                                                             {ValidationPoint::kNextState, "next_state"}};
  return kChoices;
}

struct AdaptiveWeightsConfig {
  WeightFitConfig fit;
  double tau_c = 1e-4;                 ///< min change of the true cost for a new sample
  double tau_x_m = 0.005;              ///< initial min change of the agents' positions [m]
  double tau_e = 0.01;                 ///< max weighted mean squared residual to adopt a fit
  double forgetting = 0.99;            ///< initial w_t
  std::array<double, 2> forgetting_range{0.95, 1.0};  ///< (l_w, u_w) of the redraw
  std::array<double, 2> tau_x_range_m{0.001, 0.01};   ///< (l_tau_x, u_tau_x) of the redraw
  bool fail_on_solver_failure = true;  ///< a failed fit fails the run (else: keep the weights)
  ValidationPoint validation = ValidationPoint::kPlan;  ///< where line 11 observes c*_{t+1}
  void validate() const;               ///< throws FieldError naming the key
  template <class Archive>
  void serialize(Archive& a) {
    a.inline_fields(fit);
    a.field("tau_c", tau_c, kNonNegative);
    a.field("tau_x_m", tau_x_m, kNonNegative);
    a.field("tau_e", tau_e, kPositive);
    a.field("forgetting", forgetting, ValueRange::above(0).at_most(1));
    a.field("forgetting_range", forgetting_range, ValueRange::above(0).at_most(1));  // each end
    a.field("tau_x_range_m", tau_x_range_m, kNonNegative);
    a.field("fail_on_solver_failure", fail_on_solver_failure);
    a.field("validation", validation);
  }
};

struct AdaptiveWeightsStats {
  long steps = 0;          ///< observe() calls
  long gate_open = 0;      ///< line 1 passed: a sample was added and a fit attempted
  long fits_ok = 0;        ///< fits that returned an optimum
  long fits_failed = 0;    ///< solver failures (or insufficient data)
  long adopted = 0;        ///< line 5 passed: weights replaced
  long redraws = 0;        ///< line 12 fired: w_t and tau_x redrawn, a <- true
  std::string last_status = "not_set";
  std::string last_solver_message;
  double last_residual = 0.0;
  double last_scale = 1.0, last_intercept = 0.0;
};

class AdaptiveWeights {
 public:
  AdaptiveWeights(Eigen::VectorXd initial_weights, AdaptiveWeightsConfig config);

  /// Lines 1-7, with the true cost c*_t and basis values f(x_t) observed at positions x_t
  /// (2 x M, stacked). In next_state mode, a validation left pending by validate() is completed
  /// first, with this true cost as its c*_{t+1}. Throws std::runtime_error on a solver failure
  /// when so configured.
  void observe(double true_cost, const Eigen::Ref<const Eigen::VectorXd>& basis_values,
               const Eigen::Ref<const Eigen::Matrix2Xd>& positions);

  /// Lines 12-19: `surrogate_now` = alpha^T f(x_t), `surrogate_next` = alpha^T f(x_plan),
  /// `true_cost_next` = c* at the plan (read in plan mode only). Redraws use `rng`; in
  /// next_state mode the decision waits for the next observe(), so `rng` must outlive it.
  void validate(double surrogate_now, double true_cost_next, double surrogate_next, Rng& rng);

  /// Whether validate() reads its true_cost_next (plan mode): a caller may skip evaluating it.
  bool validates_at_plan() const { return config_.validation == ValidationPoint::kPlan; }
  /// A next_state validation waits for the next observe().
  bool validation_pending() const { return pending_.has_value(); }

  const Eigen::VectorXd& weights() const { return weights_; }
  const AdaptiveWeightsStats& stats() const { return stats_; }
  bool active() const { return active_; }
  double forgetting() const { return forgetting_; }
  double tau_x_m() const { return tau_x_; }

 private:
  AdaptiveWeightsConfig config_;
  Eigen::VectorXd weights_;
  RankOneStatistics statistics_;
  WeightFitter fitter_;
  WeightFitResult fit_;
  AdaptiveWeightsStats stats_;
  // Lines 12-17 of a next_state validation, waiting for c*_{t+1}.
  struct PendingValidation {
    double true_cost_now;   // c*_t
    double surrogate_now;   // c_t
    double surrogate_next;  // c_{t+1}
    Rng* rng;
  };
  void decide(bool true_cost_did_not_fall, bool surrogate_did_not_rise, Rng& rng);  // lines 12-17

  std::optional<PendingValidation> pending_;
  Eigen::Matrix2Xd previous_positions_;
  double previous_true_cost_ = 0.0;
  double current_true_cost_ = 0.0;
  bool has_previous_ = false;
  bool active_ = true;  // a_t
  long fits_ = 0;       // i
  double forgetting_;
  double tau_x_;
};

}  // namespace formbench
