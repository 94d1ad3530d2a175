#pragma once
// BasisSet: the N basis functions of the surrogate c(x) = alpha^T f(x), eq. (linear_combo).
// It fills f(x) (N values) and, when asked, the gradient matrix of Theorem 1 (lesq):
//     A = [vec grad f_0(x) ... vec grad f_{N-1}(x)]   (2M x N),
// where vec stacks a 2 x M gradient column by column: (d/dx_1, d/dy_1, d/dx_2, ...), the same
// layout as Eigen's column-major storage of the 2 x M positions. Then grad c(x) = A alpha, and
// Theorem 1's condition "the gradients are linearly independent" is sigma_min(A) > 0.
#include <memory>
#include <string>
#include <vector>

#include "formbench/costs/basis_function.hpp"

namespace formbench {

class BasisSet {
 public:
  /// Throws std::invalid_argument for an empty list or a bad spec (see make_basis_function).
  explicit BasisSet(const std::vector<BasisSpec>& specs);

  int size() const { return static_cast<int>(functions_.size()); }
  const BasisFunction& function(int i) const { return *functions_.at(static_cast<size_t>(i)); }
  const std::vector<BasisSpec>& specs() const { return specs_; }
  std::vector<std::string> names() const;

  /// Before a plan: each function fixes its neighbour sets from the agents' current positions x
  /// (BasisFunction::prepare; a no-op for the neighbour kinds all and within_radius).
  void prepare(const Eigen::Ref<const Eigen::Matrix2Xd>& x, const CostContext& context);

  /// f(x) into values (length N, sized by the caller). Allocates only as BasisFunction::value.
  void values(const Eigen::Ref<const Eigen::Matrix2Xd>& x, const CostContext& context,
              Eigen::Ref<Eigen::VectorXd> values) const;
  /// f(x) into values (length N) and A into gradients (2M x N), both sized by the caller.
  /// Allocates only as BasisFunction::value.
  void values_and_gradients(const Eigen::Ref<const Eigen::Matrix2Xd>& x, const CostContext& context,
                            Eigen::Ref<Eigen::VectorXd> values,
                            Eigen::Ref<Eigen::MatrixXd> gradients) const;

 private:
  std::vector<BasisSpec> specs_;
  std::vector<std::unique_ptr<BasisFunction>> functions_;
};

/// sigma_min(A) for Theorem 1's diagnostic: the smallest of the N singular values of the 2M x N
/// gradient matrix, or 0 when 2M < N (then N gradients in R^{2M} are always dependent).
/// `workspace` is a Jacobi SVD of the gradients' size (built once per trial): then no allocation.
double smallest_singular_value(const Eigen::MatrixXd& gradients,
                               Eigen::JacobiSVD<Eigen::MatrixXd>& workspace);

}  // namespace formbench
