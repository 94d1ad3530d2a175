#include "formbench/planner/adaptive_weights.hpp"

#include <cmath>
#include <stdexcept>

namespace formbench {

void AdaptiveWeightsConfig::validate() const {
  check_fields(*this);
  for (const auto& [key, range] : {std::pair{"forgetting_range", forgetting_range}, std::pair{"tau_x_range_m", tau_x_range_m}})
    if (!(range[0] <= range[1]))
      throw FieldError(key, "must satisfy low <= high, got [" + format_value(range[0]) + ", " +
                                format_value(range[1]) + "]");
}

AdaptiveWeights::AdaptiveWeights(Eigen::VectorXd initial_weights, AdaptiveWeightsConfig config)
    : config_(std::move(config)),
      weights_(std::move(initial_weights)),
      statistics_(static_cast<int>(weights_.size())),
      fitter_(config_.fit),
      forgetting_(config_.forgetting),
      tau_x_(config_.tau_x_m) {
  config_.validate();
  config_.fit.validate_for(static_cast<int>(weights_.size()));
  // Everything a fit writes is sized here: the first fit can come at any step of a trial.
  fitter_.reserve(static_cast<int>(weights_.size()), fit_);
  stats_.last_status.reserve(kSolverMessageCapacity);
  stats_.last_solver_message.reserve(kSolverMessageCapacity);
}

void AdaptiveWeights::observe(double true_cost, const Eigen::Ref<const Eigen::VectorXd>& basis_values,
                              const Eigen::Ref<const Eigen::Matrix2Xd>& positions) {
  ++stats_.steps;
  if (pending_) {  // next_state: this true cost is the pending validation's c*_{t+1}
    const PendingValidation p = *pending_;
    pending_.reset();
    decide(true_cost >= p.true_cost_now, p.surrogate_next <= p.surrogate_now, *p.rng);
  }
  current_true_cost_ = true_cost;
  const bool unique = has_previous_ && std::fabs(true_cost - previous_true_cost_) > config_.tau_c &&
                      (positions - previous_positions_).norm() > tau_x_;
  if (active_ && unique) {  // line 1
    ++stats_.gate_open;
    statistics_.add(basis_values, true_cost, forgetting_);  // line 2
    fitter_.fit(statistics_, fit_);                          // line 3
    ++fits_;                                                 // line 4
    stats_.last_status = to_string(fit_.status);
    stats_.last_solver_message = fit_.solver_message;
    if (fit_.ok()) {
      ++stats_.fits_ok;
      stats_.last_residual = statistics_.mean_residual(fit_.weights, fit_.scale, fit_.intercept);
      stats_.last_scale = fit_.scale;
      stats_.last_intercept = fit_.intercept;
      if (fits_ > weights_.size() && stats_.last_residual < config_.tau_e) {  // line 5
        weights_ = fit_.weights;
        ++stats_.adopted;
      }
    } else {
      ++stats_.fits_failed;
      if (fit_.status == WeightFitStatus::kSolverFailed && config_.fail_on_solver_failure)
        throw std::runtime_error("weight fit failed: " + std::string(to_string(fit_.status)) + " (" +
                                 fit_.solver_message + ")");
    }
  }
  previous_true_cost_ = true_cost;
  previous_positions_ = positions;
  has_previous_ = true;
}

void AdaptiveWeights::validate(double surrogate_now, double true_cost_next, double surrogate_next,
                               Rng& rng) {
  if (config_.validation == ValidationPoint::kNextState) {
    pending_ = PendingValidation{current_true_cost_, surrogate_now, surrogate_next, &rng};
    return;
  }
  decide(true_cost_next >= current_true_cost_, surrogate_next <= surrogate_now, rng);
}

void AdaptiveWeights::decide(bool true_cost_did_not_fall, bool surrogate_did_not_rise, Rng& rng) {
  if (true_cost_did_not_fall && surrogate_did_not_rise) {  // line 12
    forgetting_ = rng.uniform(config_.forgetting_range[0], config_.forgetting_range[1]);
    tau_x_ = rng.uniform(config_.tau_x_range_m[0], config_.tau_x_range_m[1]);
    active_ = true;
    ++stats_.redraws;
  } else {
    active_ = false;
  }
}

}  // namespace formbench
