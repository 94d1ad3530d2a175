#pragma once
// The look-ahead-point map of the Robotarium v1 simulator (create_si_to_uni_mapping and
// create_uni_to_si_dynamics; docs/design/robotarium.md section 2). Every formbench controller
// speaks single-integrator velocities of the point xi a distance d ahead of a robot's centre:
//
//   xi = p + d (cos th, sin th)
//   SI -> unicycle:  v = cos th ux + sin th uy,   w = (-sin th ux + cos th uy) / d,
//                    then (v1 only) w is clamped to [-limit, +limit]   ([v; w] = diag(1, 1/d) R^T u)
//   unicycle -> SI:  u = R(th) diag(1, d) [v; w]
//
// Poses are 3 x N [x; y; theta]; SI velocities and points 2 x N; unicycle commands 2 x N [v; w].
// Outputs are resized to N columns (no allocation when they already have N).
#include <Eigen/Dense>

namespace formbench {

void lookahead_points(const Eigen::Matrix3Xd& poses, double projection_distance_m,
                      Eigen::Matrix2Xd& out);

/// SI velocities of the look-ahead points -> (v, w), with the v1 clamp of w to +-angular_limit.
void si_to_unicycle(const Eigen::Matrix3Xd& poses, const Eigen::Matrix2Xd& si,
                    double projection_distance_m, double angular_limit_rad_s,
                    Eigen::Matrix2Xd& vw_out);

/// (v, w) -> SI velocities of the look-ahead points (exact inverse of the unclamped map).
void unicycle_to_si(const Eigen::Matrix3Xd& poses, const Eigen::Matrix2Xd& vw,
                    double projection_distance_m, Eigen::Matrix2Xd& si_out);

}  // namespace formbench
