#include "formbench/sim/safety_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "formbench/sim/unicycle.hpp"

namespace formbench {

SafetyMonitor::SafetyMonitor(int num_robots, Arena arena, RobotariumConstants c)
    : arena_(arena), constants_(c) {
  if (num_robots < 0) throw std::invalid_argument("SafetyMonitor: negative robot count");
  constants_.validate();
  boundary_.assign(static_cast<std::size_t>(num_robots), 0);
  collision_.assign(static_cast<std::size_t>(num_robots), 0);
}

void SafetyMonitor::check(const Eigen::Matrix3Xd& poses, const Eigen::Matrix2Xd& unclipped_commands) {
  const Eigen::Index n = num_robots();
  if (poses.cols() != n || unclipped_commands.cols() != n)
    throw std::invalid_argument("SafetyMonitor::check: expected " + std::to_string(n) +
                                " robots, got " + std::to_string(poses.cols()) + " poses and " +
                                std::to_string(unclipped_commands.cols()) + " commands");
  ++steps_;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double x = poses(0, i);
    const double y = poses(1, i);
    if (x < arena_.x_min || x > arena_.x_max || y < arena_.y_min || y > arena_.y_max)
      ++boundary_[static_cast<std::size_t>(i)];
  }
  const double offset = constants_.collision_offset_m;
  const double limit_squared = constants_.collision_diameter_m * constants_.collision_diameter_m;
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    const Eigen::Vector2d ci(poses(0, i) + offset * std::cos(poses(2, i)),
                             poses(1, i) + offset * std::sin(poses(2, i)));
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const Eigen::Vector2d cj(poses(0, j) + offset * std::cos(poses(2, j)),
                               poses(1, j) + offset * std::sin(poses(2, j)));
      if ((ci - cj).squaredNorm() <= limit_squared) {
        ++collision_[static_cast<std::size_t>(i)];
        ++collision_[static_cast<std::size_t>(j)];
      }
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (exceeds_actuator_limits(unclipped_commands.col(i), constants_)) {
      ++actuator_steps_;
      break;
    }
  }
}

SafetyCounts SafetyMonitor::counts() const {
  SafetyCounts c;
  if (!boundary_.empty()) {
    c.boundary = *std::max_element(boundary_.begin(), boundary_.end());
    c.collision = *std::max_element(collision_.begin(), collision_.end());
  }
  c.actuator = actuator_steps_;
  return c;
}

}  // namespace formbench
