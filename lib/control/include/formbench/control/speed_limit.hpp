#pragma once
// Speed clip: every column u_i of a 2 x N velocity array with |u_i| > v_max is scaled to
// |u_i| = v_max, keeping its direction (the Robotarium barrier certificate pre-scales the same way).
#include <Eigen/Dense>

namespace formbench {

/// Robotarium GRITSbot maximum linear speed [m/s] (docs/design/robotarium.md, section 1).
inline constexpr double kRobotariumSpeedLimitMS = 0.2;

/// Clip each column of `velocities` to norm <= `speed_limit_m_s` (> 0). Allocation-free.
void clip_speeds(Eigen::Matrix2Xd& velocities, double speed_limit_m_s);

}  // namespace formbench
