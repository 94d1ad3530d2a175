// A test-only basis function, to show what adding one costs: this file and its registration line.
// centroid: f = |c - p|^2 with c = (1/M) sum_i x_i the agents' centroid and p the payload, so
// df/dx_i = 2 (c - p) / M: it pulls the formation's centre onto the payload.
#include "formbench/costs/basis_function.hpp"

namespace {
using namespace formbench;

class CentroidBasis final : public BasisFunction {
 public:
  std::string name() const override { return "centroid"; }
  double value(const Eigen::Ref<const Eigen::Matrix2Xd>& x, const CostContext& context) const override {
    return x.cols() == 0 ? 0.0 : (x.rowwise().mean() - context.payload).squaredNorm();
  }
  double value_and_gradient(const Eigen::Ref<const Eigen::Matrix2Xd>& x, const CostContext& context,
                            Eigen::Ref<Eigen::Matrix2Xd> grad) const override {
    if (x.cols() == 0) return 0.0;
    const Vec2 offset = x.rowwise().mean() - context.payload;
    grad.colwise() = (2.0 / static_cast<double>(x.cols())) * offset;
    return offset.squaredNorm();
  }
};

const bool centroid_registered = register_basis_function(
    {"centroid", "test-only: |centroid of the agents - payload|^2", false, {}, nullptr,
     [](const BasisSpec&) -> std::unique_ptr<BasisFunction> { return std::make_unique<CentroidBasis>(); }});

}  // namespace
