#pragma once
// RobotariumConstants: the GRITSBot and arena constants of the Robotarium Python simulator as it
// was when the paper's experiments ran (pre-2.0 "v1", robotarium_python_simulator @ 5ec16db;
// every value is listed in docs/design/robotarium.md section 1). The paper (Sec. exp_and_results)
// runs every trial in that simulator, so formbench reproduces it rather than a newer version.
//
//   max linear speed  = r * max wheel speed = 0.016 * 12.5 = 0.2 m/s
//   largest |w| the wheel clip allows at v = 0 is 2 r wmax / l = 3.81 rad/s (l = 0.105)
#include <numbers>

namespace formbench {

struct RobotariumConstants {
  double dt_s = 0.033;                    ///< simulator time step
  double wheel_radius_m = 0.016;          ///< r
  double base_length_m = 0.105;           ///< l, wheel track (v1; v2 uses 0.11)
  double max_wheel_speed_rad_s = 12.5;    ///< each wheel is clipped to +-this
  double projection_distance_m = 0.05;    ///< d, look-ahead distance of the SI <-> unicycle map
  double angular_velocity_limit_rad_s = std::numbers::pi;  ///< v1 clamp of w in the SI -> (v, w) map
  double collision_offset_m = 0.025;      ///< collision check point, forward of the centre
  double collision_diameter_m = 0.135;    ///< two check points this close (or closer) collide
  double robot_radius_m = 0.055;          ///< physical radius (drawing, scene checks)

  /// Throws FieldError naming the first constant that is not positive and finite (collision_offset_m:
  /// not >= 0). The constants are fixed (no config sets them), so they have no field list.
  void validate() const;
};

}  // namespace formbench
