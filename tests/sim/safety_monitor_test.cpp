// Robotarium v1 per-step safety checks: counted per robot, reported as the max over robots.
#include <catch2/catch.hpp>

#include <numbers>

#include "formbench/sim/safety_monitor.hpp"

namespace formbench {

TEST_CASE("safety monitor: colliding pair, out-of-bounds robot, actuator violation", "[sim][safety]") {
  SafetyMonitor monitor(4);
  Eigen::Matrix3Xd poses(3, 4);
  // Robots 0 and 1 face each other 0.17 m apart: check points 0.17 - 2 * 0.025 = 0.12 <= 0.135.
  poses.col(0) << 0.0, 0.0, 0.0;
  poses.col(1) << 0.17, 0.0, std::numbers::pi;
  poses.col(2) << 1.7, 0.5, 0.0;   // outside x_max = 1.6
  poses.col(3) << -1.0, -0.5, 0.0;
  Eigen::Matrix2Xd commands = Eigen::Matrix2Xd::Zero(2, 4);
  for (int step = 0; step < 3; ++step) monitor.check(poses, commands);
  CHECK(monitor.collision_per_robot() == std::vector<long>{3, 3, 0, 0});
  CHECK(monitor.boundary_per_robot() == std::vector<long>{0, 0, 3, 0});
  CHECK(monitor.counts().collision == 3);
  CHECK(monitor.counts().boundary == 3);
  CHECK(monitor.counts().actuator == 0);
  // Two robots over the wheel limit in one step count as one actuator step.
  commands.col(0) << 0.3, 0.0;
  commands.col(3) << 0.0, 5.0;
  monitor.check(poses, commands);
  CHECK(monitor.counts().actuator == 1);
  CHECK(monitor.steps_checked() == 4);
}

TEST_CASE("safety monitor: the check points sit 0.025 m ahead, arena edges are inside", "[sim][safety]") {
  SafetyMonitor monitor(2);
  Eigen::Matrix3Xd poses(3, 2);
  // Back to back 0.1 m apart: check points 0.15 apart, no collision even though centres are close.
  poses.col(0) << 0.0, 0.0, std::numbers::pi;
  poses.col(1) << 0.1, 0.0, 0.0;
  monitor.check(poses, Eigen::Matrix2Xd::Zero(2, 2));
  CHECK(monitor.counts().collision == 0);
  // Exactly on the walls is not outside.
  poses.col(0) << -1.6, 1.0, 0.0;
  poses.col(1) << 1.6, -1.0, 0.0;
  monitor.check(poses, Eigen::Matrix2Xd::Zero(2, 2));
  CHECK(monitor.counts().boundary == 0);
  poses(1, 1) = -1.0 - 1e-9;
  monitor.check(poses, Eigen::Matrix2Xd::Zero(2, 2));
  CHECK(monitor.boundary_per_robot() == std::vector<long>{0, 1});
  CHECK_THROWS_AS(monitor.check(poses, Eigen::Matrix2Xd::Zero(2, 3)), std::invalid_argument);
  CHECK_THROWS_AS(SafetyMonitor(-1), std::invalid_argument);
}

}  // namespace formbench
