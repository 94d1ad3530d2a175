#pragma once
// SafetyMonitor: the per-step checks of the Robotarium v1 simulator (_validate,
// docs/design/robotarium.md section 5). They only record; they never stop a run. Call check() at
// the start of each step, on the poses before the step and the commands before the wheel clip.
//
//   boundary   robot i's centre has x < x_min, x > x_max, y < y_min or y > y_max (no margin)
//              -> boundary[i] += 1
//   collision  pair i < j with |c_i - c_j| <= collision_diameter, where
//              c = p + collision_offset (cos th, sin th)  -> collision[i] += 1, collision[j] += 1
//   actuator   some robot's command has a wheel faster than max_wheel_speed -> actuator += 1
//
// The v1 end-of-script report gives the maximum over robots of the boundary and collision
// counts and the number of steps with an actuator violation; counts() returns exactly that.
// (v1 kept its error dict as a mutable default argument shared by all instances in a process;
// formbench keeps the counts per monitor, so trials never leak counts into each other.)
#include <Eigen/Dense>
#include <vector>

#include "formbench/scene/scene.hpp"
#include "formbench/sim/robotarium_constants.hpp"

namespace formbench {

struct SafetyCounts {
  long boundary = 0;   ///< max over robots of the steps that robot was outside the arena
  long collision = 0;  ///< max over robots of the (step, partner) collisions that robot was in
  long actuator = 0;   ///< steps in which any commanded wheel speed exceeded the limit
};

class SafetyMonitor {
 public:
  /// Throws std::invalid_argument for a negative robot count or invalid constants.
  explicit SafetyMonitor(int num_robots, Arena arena = {}, RobotariumConstants c = {});

  /// Record one step. Throws std::invalid_argument when the column counts are not num_robots.
  void check(const Eigen::Matrix3Xd& poses, const Eigen::Matrix2Xd& unclipped_commands);

  SafetyCounts counts() const;
  const std::vector<long>& boundary_per_robot() const { return boundary_; }
  const std::vector<long>& collision_per_robot() const { return collision_; }
  long steps_checked() const { return steps_; }
  int num_robots() const { return static_cast<int>(boundary_.size()); }

 private:
  Arena arena_;
  RobotariumConstants constants_;
  std::vector<long> boundary_;
  std::vector<long> collision_;
  long actuator_steps_ = 0;
  long steps_ = 0;
};

}  // namespace formbench
