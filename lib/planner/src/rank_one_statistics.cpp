#include "formbench/planner/rank_one_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace formbench {

RankOneStatistics::RankOneStatistics(int num_basis) {
  if (num_basis < 1)
    throw std::invalid_argument("RankOneStatistics: num_basis must be >= 1, got " +
                                std::to_string(num_basis));
  gram_.setZero(num_basis, num_basis);
  cross_.setZero(num_basis);
  basis_sum_.setZero(num_basis);
}

void RankOneStatistics::add(const Eigen::Ref<const Eigen::VectorXd>& basis_values,
                            double true_cost, double forgetting) {
  const int n = num_basis();
  if (basis_values.size() != n)
    throw std::invalid_argument("RankOneStatistics::add: expected " + std::to_string(n) +
                                " basis values, got " + std::to_string(basis_values.size()));
  if (!(forgetting >= 0.0 && forgetting <= 1.0))
    throw std::invalid_argument("RankOneStatistics::add: forgetting factor must be in [0, 1], got " +
                                std::to_string(forgetting));
  if (!std::isfinite(true_cost) || !basis_values.allFinite())
    throw std::invalid_argument("RankOneStatistics::add: non-finite basis value or true cost");

  // Plain loops on the preallocated buffers: no temporaries, no allocation per sample.
  for (int j = 0; j < n; ++j) {
    const double fj = basis_values[j];
    for (int i = 0; i < n; ++i) gram_(i, j) = forgetting * (gram_(i, j) + basis_values[i] * fj);
    cross_[j] = forgetting * (cross_[j] + fj * true_cost);
    basis_sum_[j] = forgetting * (basis_sum_[j] + fj);
  }
  cost_energy_ = forgetting * (cost_energy_ + true_cost * true_cost);
  weight_sum_ = forgetting * (weight_sum_ + 1.0);
  cost_sum_ = forgetting * (cost_sum_ + true_cost);
  ++sample_count_;
}

void RankOneStatistics::reset() {
  gram_.setZero();
  cross_.setZero();
  basis_sum_.setZero();
  cost_energy_ = weight_sum_ = cost_sum_ = 0.0;
  sample_count_ = 0;
}

double RankOneStatistics::residual(const Eigen::Ref<const Eigen::VectorXd>& weights, double scale,
                                   double intercept) const {
  const int n = num_basis();
  if (weights.size() != n)
    throw std::invalid_argument("RankOneStatistics::residual: expected " + std::to_string(n) +
                                " weights, got " + std::to_string(weights.size()));
  double quadratic = 0.0;  // a^T R a
  for (int j = 0; j < n; ++j) {
    double column = 0.0;
    for (int i = 0; i < n; ++i) column += gram_(i, j) * weights[i];
    quadratic += column * weights[j];
  }
  const double aq = weights.dot(basis_sum_);
  const double ap = weights.dot(cross_);
  const double value = scale * scale * quadratic + 2.0 * scale * intercept * aq +
                       intercept * intercept * weight_sum_ - 2.0 * scale * ap -
                       2.0 * intercept * cost_sum_ + cost_energy_;
  return std::max(0.0, value);
}

double RankOneStatistics::mean_residual(const Eigen::Ref<const Eigen::VectorXd>& weights,
                                        double scale, double intercept) const {
  if (weight_sum_ <= 0.0) return 0.0;
  return residual(weights, scale, intercept) / weight_sum_;
}

}  // namespace formbench
