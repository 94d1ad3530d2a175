#pragma once
// Box shape (the FS method's fixed formation, and the AF nominal configuration).
//
//   slots in the box frame, order FL, FR, RR, RL (docs/design/affine_formation.md §0):
//     FL (+a, +b), FR (+a, -b), RR (-a, -b), RL (-a, +b)      a = half length, b = half width
//   world slot_c = p_L + R(psi) offset_c, with psi = 0 (world-fixed box) or the leader's direction
//   of travel psi <- psi + (1 - exp(-dt/tau)) wrap(atan2(v_L) - psi), held while |v_L| is ~0.
//
// Defaults a = b = 0.25 m: corners 0.354 m from the leader and 0.5 m from their neighbours, far
// above the 0.17 m barrier safety radius, and the same box the scene generator starts agents in.
#include <Eigen/Dense>
#include <string_view>

#include "formbench/core/fields.hpp"
#include "formbench/scene/scene.hpp"

namespace formbench {

enum class BoxOrientation { kWorldFixed, kLeaderHeading };
inline std::span<const EnumChoice<BoxOrientation>> enum_choices(BoxOrientation) {
  static constexpr EnumChoice<BoxOrientation> kChoices[] = {
      {BoxOrientation::kWorldFixed, "world_fixed"}, {BoxOrientation::kLeaderHeading, "leader_heading"}};
  return kChoices;
}

enum class BoxCorner { kFrontLeft = 0, kFrontRight = 1, kRearRight = 2, kRearLeft = 3 };
inline constexpr int kBoxCorners = 4;

struct BoxShapeConfig {
  double half_length_m = 0.25;  ///< a: along the box's forward (x / heading) axis
  double half_width_m = 0.25;   ///< b: across it
  BoxOrientation orientation = BoxOrientation::kWorldFixed;
  /// Below this leader speed [m/s] the heading is held (atan2 of a ~0 vector is noise).
  double heading_min_speed_m_s = 0.01;
  /// First-order smoothing time constant of the heading [s]; 0 = follow the velocity direction
  /// at once. Smoothing stops the box from snapping round when the leader switches waypoints.
  double heading_time_constant_s = 0.5;

  /// Throws FieldError naming the bad key.
  void validate() const { check_fields(*this); }
  template <class Archive>
  void serialize(Archive& a) {
    a.field("half_length_m", half_length_m, kPositive);
    a.field("half_width_m", half_width_m, kPositive);
    a.field("orientation", orientation);
    a.field("heading_min_speed_m_s", heading_min_speed_m_s, kNonNegative);
    a.field("heading_time_constant_s", heading_time_constant_s, kNonNegative);
  }
  /// The smallest distance between two slots or between a slot and the leader [m]; compare it
  /// with the barrier certificate's safety radius.
  double min_slot_separation_m() const;
};

/// Corner offsets in the box frame, 2 x 4, FL FR RR RL.
Eigen::Matrix<double, 2, kBoxCorners> box_corner_offsets(const BoxShapeConfig& config);
/// AF nominal configuration r, 2 x 5: the leader at the origin, then FL FR RR RL.
Eigen::Matrix<double, 2, kBoxCorners + 1> box_nominal_configuration(const BoxShapeConfig& config);

class BoxShape {
 public:
  /// `initial_heading_rad`: the leader's start heading (used only for kLeaderHeading).
  explicit BoxShape(BoxShapeConfig config, double initial_heading_rad = 0.0);
  /// The same heading rules around other slot offsets (2 x M, formation_shape.hpp).
  BoxShape(BoxShapeConfig config, Eigen::Matrix2Xd offsets, double initial_heading_rad);

  /// Advance the heading with the leader's velocity over dt_s (> 0); no-op when world-fixed.
  void update_heading(const Vec2& leader_velocity, double dt_s);
  /// Set the heading [rad] (world-fixed boxes stay at 0).
  void reset(double heading_rad);
  /// The box's current heading [rad]; always 0 when world-fixed.
  double heading_rad() const { return heading_rad_; }

  /// World slots around the leader, 2 x M (for the box 2 x 4, FL FR RR RL).
  Eigen::Matrix2Xd slots(const Vec2& leader) const;
  /// The same into `out` (resized to 2 x M); allocation-free once it has that size.
  void slots_into(const Vec2& leader, Eigen::Matrix2Xd& out) const;
  int num_slots() const { return static_cast<int>(offsets_.cols()); }

  const BoxShapeConfig& config() const { return config_; }

 private:
  BoxShapeConfig config_;
  Eigen::Matrix2Xd offsets_;
  double heading_rad_ = 0.0;
};

}  // namespace formbench
