#include "formbench/costs/cost_context.hpp"

#include <stdexcept>
#include <string>

namespace formbench {

CostContext make_cost_context(const Scene& scene, const Vec2& payload) {
  CostContext context;
  context.payload = payload;
  context.threats = &scene.threats;
  context.obstacles = &scene.obstacles;
  return context;
}

void copy_agent_positions(const Eigen::Ref<const Eigen::MatrixXd>& robots,
                          Eigen::Ref<Eigen::Matrix2Xd> out) {
  if (robots.rows() < 2 || robots.cols() != out.cols() + 1) {
    throw std::invalid_argument(
        "copy_agent_positions: expected a 2 x (1 + M) or 3 x (1 + M) matrix with the leader in "
        "column 0 and a 2 x M output, got " + std::to_string(robots.rows()) + " x " +
        std::to_string(robots.cols()) + " for " + std::to_string(out.cols()) + " agents");
  }
  out = robots.block(0, 1, 2, out.cols());
}

}  // namespace formbench
