#pragma once
// Single-integrator position controller of the Robotarium v1 simulator
// (create_si_position_controller, docs/design/robotarium.md section 4):
//
//   u_i = gain (goal_i - p_i),  then any column with |u_i| > limit is scaled to |u_i| = limit
//
// v1 defaults are gain 1 and limit 0.15 m/s; formbench passes both explicitly.
#include <Eigen/Dense>

namespace formbench {

/// positions, goals and out are 2 x N. Throws std::invalid_argument when the column counts differ.
void si_position_controller(const Eigen::Matrix2Xd& positions, const Eigen::Matrix2Xd& goals,
                            double gain, double magnitude_limit_m_s, Eigen::Matrix2Xd& out);

/// One robot: gain (goal - position), scaled down to magnitude_limit when longer.
Eigen::Vector2d si_position_control(const Eigen::Vector2d& position, const Eigen::Vector2d& goal,
                                    double gain, double magnitude_limit_m_s);

}  // namespace formbench
