#include "formbench/sim/unicycle.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace formbench {

Eigen::Vector2d wheel_speeds(const Eigen::Vector2d& vw, const RobotariumConstants& c) {
  const double scale = 1.0 / (2.0 * c.wheel_radius_m);
  return {scale * (2.0 * vw[0] - c.base_length_m * vw[1]),
          scale * (2.0 * vw[0] + c.base_length_m * vw[1])};
}

Eigen::Vector2d unicycle_from_wheels(const Eigen::Vector2d& wheels, const RobotariumConstants& c) {
  return {c.wheel_radius_m / 2.0 * (wheels[0] + wheels[1]),
          c.wheel_radius_m / c.base_length_m * (wheels[1] - wheels[0])};
}

Eigen::Vector2d saturate_wheels(const Eigen::Vector2d& vw, const RobotariumConstants& c) {
  Eigen::Vector2d wheels = wheel_speeds(vw, c);
  for (int k = 0; k < 2; ++k)
    if (std::abs(wheels[k]) > c.max_wheel_speed_rad_s)
      wheels[k] = std::copysign(c.max_wheel_speed_rad_s, wheels[k]);
  return unicycle_from_wheels(wheels, c);
}

bool exceeds_actuator_limits(const Eigen::Vector2d& vw, const RobotariumConstants& c) {
  return wheel_speeds(vw, c).cwiseAbs().maxCoeff() > c.max_wheel_speed_rad_s;
}

void step_unicycles(Eigen::Matrix3Xd& poses, const Eigen::Matrix2Xd& commands,
                    const RobotariumConstants& c) {
  if (poses.cols() != commands.cols())
    throw std::invalid_argument("step_unicycles: " + std::to_string(poses.cols()) + " poses but " +
                                std::to_string(commands.cols()) + " commands");
  for (Eigen::Index i = 0; i < poses.cols(); ++i) {
    const Eigen::Vector2d vw = saturate_wheels(commands.col(i), c);
    const double theta = poses(2, i);
    poses(0, i) += c.dt_s * vw[0] * std::cos(theta);
    poses(1, i) += c.dt_s * vw[0] * std::sin(theta);
    const double next = theta + c.dt_s * vw[1];
    poses(2, i) = std::atan2(std::sin(next), std::cos(next));
  }
}

}  // namespace formbench
