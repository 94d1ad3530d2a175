#pragma once
// Unicycle kinematics and per-wheel saturation of the Robotarium v1 simulator (the paper runs
// every trial in it, Sec. exp_and_results; docs/design/robotarium.md section 1).
//
//   wheels   wl = (2v - l w) / (2r),   wr = (2v + l w) / (2r)
//   inverse  v = r (wl + wr) / 2,      w = r (wr - wl) / l
//   clip     each wheel on its own: |wk| > wmax  ->  wk = wmax sign(wk)  (exactly wmax is kept),
//            so a clipped command may change direction, not only length
//   step     x += dt v cos(th), y += dt v sin(th), th += dt w, th = atan2(sin th, cos th)
//            (forward Euler with the heading from before the step)
//
// Poses are 3 x N columns [x; y; theta] (m, m, rad); commands 2 x N columns [v; w] (m/s, rad/s).
#include <Eigen/Dense>

#include "formbench/sim/robotarium_constants.hpp"

namespace formbench {

/// (v, w) -> (left, right) wheel speeds in rad/s.
Eigen::Vector2d wheel_speeds(const Eigen::Vector2d& vw, const RobotariumConstants& c);
/// (left, right) wheel speeds -> (v, w).
Eigen::Vector2d unicycle_from_wheels(const Eigen::Vector2d& wheels, const RobotariumConstants& c);
/// The simulator's clip: each wheel to +-max_wheel_speed on its own, mapped back to (v, w).
Eigen::Vector2d saturate_wheels(const Eigen::Vector2d& vw, const RobotariumConstants& c);
/// True when either wheel of (v, w) is strictly faster than max_wheel_speed.
bool exceeds_actuator_limits(const Eigen::Vector2d& vw, const RobotariumConstants& c);

/// One simulator step for every robot: clip each command, Euler with the old heading, wrap the
/// heading to (-pi, pi]. Throws std::invalid_argument when the column counts differ.
void step_unicycles(Eigen::Matrix3Xd& poses, const Eigen::Matrix2Xd& commands,
                    const RobotariumConstants& c);

}  // namespace formbench
