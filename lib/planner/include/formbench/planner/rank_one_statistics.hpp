#pragma once
// RankOneStatistics: the sufficient statistics of the weighted least-squares weight fit, kept
// by rank-one updates so the sample matrix F and the cost vector c* are never stored.
//
// Per accepted sample (basis values f in R^N, observed true cost c*, forgetting factor w_t in
// [0,1]), paper eqs. (grammian_update), (data_update), (desired_update):
//   R_t = w_t (R_{t-1} + f f^T)        = F^T W F
//   p_t = w_t (p_{t-1} + f c*)         = F^T W c*
//   y_t = w_t (y_{t-1} + c*^2)         = c*^T W c*
// and, for the scaled and affine fits (an intercept k multiplies the all-ones column):
//   S0_t = w_t (S0_{t-1} + 1)          = 1^T W 1   (the total data weight)
//   q_t  = w_t (q_{t-1} + f)           = F^T W 1
//   z_t  = w_t (z_{t-1} + c*)          = 1^T W c*
// The recursion gives sample j (added at step j) the weight W_jj = prod_{k=j}^{t} w_k: its own
// factor and every later one. (The paper's eq. (weights) prints prod_{k=1}^{M_t} w_k, the same
// for every sample, which is not what the recursion does; docs/notes/weights.md.)
//
// Residual of a fit with weights a, scale s and intercept k (eq. (expanded_cost_function) with
// the sign corrected: expanding ||F b - c||_W^2 gives -2 b^T p, the paper prints +2):
//   ||F (s a) + k 1 - c*||_W^2 = b^T R b + 2 k b^T q + k^2 S0 - 2 b^T p - 2 k z + y,  b = s a.
#include <Eigen/Dense>

namespace formbench {

class RankOneStatistics {
 public:
  /// Statistics for `num_basis` >= 1 basis functions; all buffers are allocated here, once.
  explicit RankOneStatistics(int num_basis);

  /// Fold in one sample. `basis_values` has num_basis() entries; `forgetting` in [0, 1] is
  /// w_t (1 keeps all history, 0 forgets everything including this sample).
  /// Throws std::invalid_argument on a size mismatch, a non-finite value or w_t outside [0,1].
  void add(const Eigen::Ref<const Eigen::VectorXd>& basis_values, double true_cost,
           double forgetting);
  /// Forget everything (as after construction).
  void reset();

  int num_basis() const { return static_cast<int>(cross_.size()); }
  /// Number of add() calls since construction or reset() (not weighted).
  long sample_count() const { return sample_count_; }

  const Eigen::MatrixXd& gram() const { return gram_; }        ///< R = F^T W F (N x N)
  const Eigen::VectorXd& cross() const { return cross_; }      ///< p = F^T W c*
  double cost_energy() const { return cost_energy_; }          ///< y = c*^T W c*
  double weight_sum() const { return weight_sum_; }            ///< S0 = 1^T W 1
  const Eigen::VectorXd& basis_sum() const { return basis_sum_; }  ///< q = F^T W 1
  double cost_sum() const { return cost_sum_; }                ///< z = 1^T W c*

  /// ||F (scale * weights) + intercept * 1 - c*||_W^2 from the statistics alone. Round-off
  /// can make the expanded form slightly negative when the fit is exact; it is clamped at 0.
  double residual(const Eigen::Ref<const Eigen::VectorXd>& weights, double scale = 1.0,
                  double intercept = 0.0) const;
  /// residual() / S0: the weighted mean squared error (0 when no weight remains).
  double mean_residual(const Eigen::Ref<const Eigen::VectorXd>& weights, double scale = 1.0,
                       double intercept = 0.0) const;

 private:
  Eigen::MatrixXd gram_;
  Eigen::VectorXd cross_;
  Eigen::VectorXd basis_sum_;
  double cost_energy_ = 0.0;
  double weight_sum_ = 0.0;
  double cost_sum_ = 0.0;
  long sample_count_ = 0;
};

}  // namespace formbench
