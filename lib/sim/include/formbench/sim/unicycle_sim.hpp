#pragma once
// UnicycleSim: the Robotarium v1 step() in one object: safety checks on the current poses and
// the unclipped commands, then wheel clip and integration (docs/design/robotarium.md section 1,
// steps 1-4; no figure, no real-time wait). Poses are owned here; read them between steps.
#include <Eigen/Dense>

#include "formbench/scene/scene.hpp"
#include "formbench/sim/robotarium_constants.hpp"
#include "formbench/sim/safety_monitor.hpp"

namespace formbench {

class UnicycleSim {
 public:
  /// Throws std::invalid_argument for invalid constants or non-finite initial poses.
  explicit UnicycleSim(Eigen::Matrix3Xd initial_poses, Arena arena = {}, RobotariumConstants c = {});

  const Eigen::Matrix3Xd& poses() const { return poses_; }
  /// Check, clip, integrate. `commands` is 2 x N [v; w] before the clip.
  void step(const Eigen::Matrix2Xd& commands);

  long steps() const { return steps_; }
  int num_robots() const { return static_cast<int>(poses_.cols()); }
  const SafetyMonitor& safety() const { return safety_; }
  const RobotariumConstants& constants() const { return constants_; }
  const Arena& arena() const { return arena_; }

 private:
  Eigen::Matrix3Xd poses_;
  Arena arena_;
  RobotariumConstants constants_;
  SafetyMonitor safety_;
  long steps_ = 0;
};

}  // namespace formbench
