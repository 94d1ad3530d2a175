#include "formbench/costs/cost_context.hpp"

#include <stdexcept>

namespace formbench {

CostContext make_cost_context(const Scene& scene, const Vec2& payload) {
  CostContext context;
  context.payload = payload;
  context.threats = &scene.threats;
  context.obstacles = &scene.obstacles;
  return context;
}

Eigen::Matrix2Xd agent_positions(const Eigen::Ref<const Eigen::MatrixXd>& robots) {
  if (robots.rows() < 2 || robots.cols() < 1) {
    throw std::invalid_argument("agent_positions: expected a 2 x (1 + M) or 3 x (1 + M) matrix "
                                "with the leader in column 0");
  }
  return robots.block(0, 1, 2, robots.cols() - 1);
}

}  // namespace formbench
