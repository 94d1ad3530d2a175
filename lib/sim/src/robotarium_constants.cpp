#include "formbench/sim/robotarium_constants.hpp"

#include <utility>

#include "formbench/core/field_error.hpp"

namespace formbench {

void RobotariumConstants::validate() const {
  for (const auto& [name, value] : {std::pair{"dt_s", dt_s}, std::pair{"wheel_radius_m", wheel_radius_m},
                                    std::pair{"base_length_m", base_length_m},
                                    std::pair{"max_wheel_speed_rad_s", max_wheel_speed_rad_s},
                                    std::pair{"projection_distance_m", projection_distance_m},
                                    std::pair{"angular_velocity_limit_rad_s", angular_velocity_limit_rad_s},
                                    std::pair{"collision_diameter_m", collision_diameter_m},
                                    std::pair{"robot_radius_m", robot_radius_m}})
    check_range(name, value, kPositive);
  check_range("collision_offset_m", collision_offset_m, kNonNegative);
}

}  // namespace formbench
