#include "formbench/planner/adam.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

namespace formbench {

Adam::Adam(const AdamConfig& config) : config_(config) { config_.validate(); }

void Adam::reset(Eigen::Index n) {
  first_moment_.setZero(n);
  second_moment_.setZero(n);
  beta1_power_ = 1.0;
  beta2_power_ = 1.0;
  steps_ = 0;
}

double Adam::step(Eigen::Ref<Eigen::VectorXd> x, const Eigen::Ref<const Eigen::VectorXd>& gradient) {
  assert(x.size() == first_moment_.size() && gradient.size() == first_moment_.size());
  ++steps_;
  beta1_power_ *= config_.beta1;
  beta2_power_ *= config_.beta2;
  const double first_correction = 1.0 / (1.0 - beta1_power_);
  const double second_correction = 1.0 / (1.0 - beta2_power_);
  // x, the moments and the gradient are distinct vectors, which the compiler cannot see through
  // Eigen::Ref: it reloaded the constants for every element. Same arithmetic, in locals.
  const double beta1 = config_.beta1, beta2 = config_.beta2;
  const double rate = config_.learning_rate, epsilon = config_.epsilon;
  double* __restrict m = first_moment_.data();
  double* __restrict v = second_moment_.data();
  double* __restrict xs = x.data();
  const double* __restrict gs = gradient.data();
  double largest = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double g = gs[i];
    m[i] = beta1 * m[i] + (1.0 - beta1) * g;
    v[i] = beta2 * v[i] + (1.0 - beta2) * g * g;
    const double m_hat = m[i] * first_correction;
    const double v_hat = v[i] * second_correction;
    const double move = rate * m_hat / (std::sqrt(v_hat) + epsilon);
    xs[i] -= move;
    largest = std::max(largest, std::abs(move));
  }
  return largest;
}

}  // namespace formbench
