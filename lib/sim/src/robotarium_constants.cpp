#include "formbench/sim/robotarium_constants.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace formbench {

void RobotariumConstants::validate() const {
  auto positive = [](double value, const char* name) {
    if (!(std::isfinite(value) && value > 0.0))
      throw std::invalid_argument(std::string("RobotariumConstants.") + name +
                                  " must be positive and finite, got " + std::to_string(value));
  };
  positive(dt_s, "dt_s");
  positive(wheel_radius_m, "wheel_radius_m");
  positive(base_length_m, "base_length_m");
  positive(max_wheel_speed_rad_s, "max_wheel_speed_rad_s");
  positive(projection_distance_m, "projection_distance_m");
  positive(angular_velocity_limit_rad_s, "angular_velocity_limit_rad_s");
  positive(collision_diameter_m, "collision_diameter_m");
  positive(robot_radius_m, "robot_radius_m");
  if (!(std::isfinite(collision_offset_m) && collision_offset_m >= 0.0))
    throw std::invalid_argument("RobotariumConstants.collision_offset_m must be >= 0 and finite");
}

}  // namespace formbench
