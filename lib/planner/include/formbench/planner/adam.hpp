#pragma once
// Adam (Kingma & Ba 2014), the optimiser of eq. (formation_planning). For gradient g_t of the
// objective at x_{t-1}, t = 1, 2, ...:
//     m_t = beta1 m_{t-1} + (1 - beta1) g_t            (first moment)
//     v_t = beta2 v_{t-1} + (1 - beta2) g_t .* g_t     (second moment)
//     x_t = x_{t-1} - lr (m_t / (1 - beta1^t)) ./ (sqrt(v_t / (1 - beta2^t)) + epsilon)
// with m_0 = v_0 = 0. The step is invariant to the gradient's scale, and each coordinate moves
// by at most about lr per iteration, so lr is a length [m] when x holds positions.
#include <Eigen/Dense>
#include "formbench/core/enum_names.hpp"
#include "formbench/core/fields.hpp"

namespace formbench {

/// Where a planning call starts. The paper names Adam but no start point; the options and how
/// the default was chosen: docs/notes/adam_warm_start.md.
enum class WarmStart {
  kPreviousPlan,         ///< the previous call's plan
  kCurrentPositions,     ///< the agents' current positions (a cold start every call)
  kPreviousPlanShifted,  ///< the previous plan moved by the payload's displacement since it was made
};
inline std::span<const EnumChoice<WarmStart>> enum_choices(WarmStart) {
  static constexpr EnumChoice<WarmStart> kChoices[] = {
      {WarmStart::kPreviousPlan, "previous_plan"},
      {WarmStart::kCurrentPositions, "current_positions"},
      {WarmStart::kPreviousPlanShifted, "previous_plan_shifted"}};
  return kChoices;
}

struct AdamConfig {
  /// Step size [m per iteration]: 5 mm, below the 6.6 mm a robot drives in one 0.033 s step at
  /// 0.2 m/s, so the plan does not jitter by more than the robots can follow.
  double learning_rate = 0.005;
  double beta1 = 0.9;      ///< Adam's default decay of the first moment
  double beta2 = 0.999;    ///< Adam's default decay of the second moment
  double epsilon = 1e-8;   ///< Adam's default guard in the denominator
  /// Adam steps per planning call, or their cap when `tolerance_m` > 0: 100 x 5 mm reach 0.5 m,
  /// the size of the formation (agents start 0.25-0.35 m from the leader), so a cold start can
  /// rearrange the whole formation.
  int iterations = 100;
  /// Convergence stop [m]: a planning call ends early once `patience` Adam steps in a row each
  /// moved no coordinate by more than this. 0 runs `iterations` steps every call (the fixed count).
  /// The paper names Adam but no stopping rule; docs/performance.md gives how the value was chosen.
  double tolerance_m = 0.0;
  /// Consecutive small steps that count as converged (>= 1); used only when tolerance_m > 0.
  /// Adam's step shrinks only once the gradient's sign oscillates, and may grow again after one
  /// small step where the first moment crosses zero, so one small step alone is not enough.
  int patience = 3;
  /// Where each planning call starts; a warm start carries the optimisation across steps.
  WarmStart warm_start = WarmStart::kPreviousPlan;
  /// Adam's state at the start of a planning call: zero moments and step count (`reset`: each
  /// call a fresh Adam, as in Kingma & Ba), or those the previous call ended with (`carried`).
  bool carry_moments = false;
  /// Throws FieldError naming the bad key.
  void validate() const { check_fields(*this); }
  template <class Archive>
  void serialize(Archive& a) {
    a.field("learning_rate", learning_rate, kPositive);
    a.field("beta1", beta1, ValueRange::at_least(0).below(1));
    a.field("beta2", beta2, ValueRange::at_least(0).below(1));
    a.field("epsilon", epsilon, kPositive);
    a.field("iterations", iterations, ValueRange::at_least(1));
    a.field("tolerance_m", tolerance_m, kNonNegative.because("0: a fixed count"));
    a.field("patience", patience, ValueRange::at_least(1));
    a.field("warm_start", warm_start);
    a.field("moments", carry_moments, "carried", "reset");
  }
};

class Adam {
 public:
  /// Throws std::invalid_argument for a bad config.
  explicit Adam(const AdamConfig& config);

  /// Zero moments and step count for an n-dimensional problem. Allocates only when n changes.
  void reset(Eigen::Index n);
  /// One update of x in place from the gradient at x (both of the size given to reset).
  /// Does not allocate.
  /// Returns the step's largest coordinate move |x_t - x_{t-1}|_inf (before any projection).
  double step(Eigen::Ref<Eigen::VectorXd> x, const Eigen::Ref<const Eigen::VectorXd>& gradient);

  /// Take over `other`'s moments and step count (same dimension afterwards).
  void copy_state(const Adam& other) {
    first_moment_ = other.first_moment_;
    second_moment_ = other.second_moment_;
    beta1_power_ = other.beta1_power_;
    beta2_power_ = other.beta2_power_;
    steps_ = other.steps_;
  }
  int steps() const { return steps_; }
  const AdamConfig& config() const { return config_; }

 private:
  AdamConfig config_;
  Eigen::VectorXd first_moment_;
  Eigen::VectorXd second_moment_;
  double beta1_power_ = 1.0;  // beta1^t, kept as a running product
  double beta2_power_ = 1.0;
  int steps_ = 0;
};

}  // namespace formbench
