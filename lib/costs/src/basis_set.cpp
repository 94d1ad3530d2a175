// GCC 12 reports a false -Wmaybe-uninitialized inside Eigen 3.4's blocked Householder code
// (TriangularMatrixVector.h), which the SVD below instantiates; silence it for this file only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include "formbench/costs/basis_set.hpp"

#include <cassert>
#include <stdexcept>

namespace formbench {

BasisSet::BasisSet(const std::vector<BasisSpec>& specs) : specs_(specs) {
  if (specs.empty()) throw std::invalid_argument("a basis set needs at least one basis function");
  functions_.reserve(specs.size());
  for (const BasisSpec& spec : specs) functions_.push_back(make_basis_function(spec));
}

std::vector<std::string> BasisSet::names() const {
  std::vector<std::string> result;
  result.reserve(functions_.size());
  for (const auto& function : functions_) result.push_back(function->name());
  return result;
}

void BasisSet::prepare(const Eigen::Ref<const Eigen::Matrix2Xd>& x, const CostContext& context) {
  for (const auto& function : functions_) function->prepare(x, context);
}

void BasisSet::values(const Eigen::Ref<const Eigen::Matrix2Xd>& x, const CostContext& context,
                      Eigen::Ref<Eigen::VectorXd> values) const {
  assert(values.size() == size());
  for (int i = 0; i < size(); ++i) {
    values(i) = functions_[static_cast<size_t>(i)]->value(x, context);
  }
}

void BasisSet::values_and_gradients(const Eigen::Ref<const Eigen::Matrix2Xd>& x,
                                    const CostContext& context, Eigen::Ref<Eigen::VectorXd> values,
                                    Eigen::Ref<Eigen::MatrixXd> gradients) const {
  assert(values.size() == size());
  assert(gradients.rows() == 2 * x.cols() && gradients.cols() == size());
  for (int i = 0; i < size(); ++i) {
    // Column i of A seen as the 2 x M gradient it stacks (columns of a Ref are contiguous).
    Eigen::Map<Eigen::Matrix2Xd> grad(gradients.col(i).data(), 2, x.cols());
    values(i) = functions_[static_cast<size_t>(i)]->value_and_gradient(x, context, grad);
  }
}

double smallest_singular_value(const Eigen::MatrixXd& gradients,
                               Eigen::JacobiSVD<Eigen::MatrixXd>& workspace) {
  if (gradients.cols() == 0) return 0.0;
  if (gradients.rows() < gradients.cols()) return 0.0;
  workspace.compute(gradients);
  return workspace.singularValues()(workspace.singularValues().size() - 1);
}

}  // namespace formbench
