#include "formbench/control/box_shape.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace formbench {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}  // namespace

double BoxShapeConfig::min_slot_separation_m() const {
  return std::min({2.0 * half_length_m, 2.0 * half_width_m, std::hypot(half_length_m, half_width_m)});
}

Eigen::Matrix<double, 2, kBoxCorners> box_corner_offsets(const BoxShapeConfig& config) {
  const double a = config.half_length_m;
  const double b = config.half_width_m;
  Eigen::Matrix<double, 2, kBoxCorners> offsets;
  offsets << a, a, -a, -a,  //
      b, -b, -b, b;
  return offsets;
}

Eigen::Matrix<double, 2, kBoxCorners + 1> box_nominal_configuration(const BoxShapeConfig& config) {
  Eigen::Matrix<double, 2, kBoxCorners + 1> nominal;
  nominal.col(0).setZero();
  nominal.rightCols<kBoxCorners>() = box_corner_offsets(config);
  return nominal;
}

BoxShape::BoxShape(BoxShapeConfig config, double initial_heading_rad) : config_(config) {
  config_.validate();
  offsets_ = box_corner_offsets(config_);
  reset(initial_heading_rad);
}

BoxShape::BoxShape(BoxShapeConfig config, Eigen::Matrix2Xd offsets, double initial_heading_rad)
    : config_(config), offsets_(std::move(offsets)) {
  config_.validate();
  if (offsets_.cols() < 1 || !offsets_.allFinite())
    throw std::invalid_argument("box shape: needs at least one finite slot offset");
  reset(initial_heading_rad);
}

void BoxShape::reset(double heading_rad) {
  heading_rad_ = config_.orientation == BoxOrientation::kWorldFixed ? 0.0
                                                                     : std::remainder(heading_rad, kTwoPi);
}

void BoxShape::update_heading(const Vec2& leader_velocity, double dt_s) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("box shape: update_heading needs dt_s > 0");
  if (config_.orientation == BoxOrientation::kWorldFixed) return;
  if (leader_velocity.norm() <= config_.heading_min_speed_m_s) return;
  const double target = std::atan2(leader_velocity.y(), leader_velocity.x());
  const double gap = std::remainder(target - heading_rad_, kTwoPi);  // the short way round
  const double fraction = config_.heading_time_constant_s > 0.0
                              ? 1.0 - std::exp(-dt_s / config_.heading_time_constant_s)
                              : 1.0;
  heading_rad_ = std::remainder(heading_rad_ + fraction * gap, kTwoPi);
}

Eigen::Matrix2Xd BoxShape::slots(const Vec2& leader) const {
  Eigen::Matrix2Xd world;
  slots_into(leader, world);
  return world;
}

void BoxShape::slots_into(const Vec2& leader, Eigen::Matrix2Xd& out) const {
  const Eigen::Matrix2d rotation = Eigen::Rotation2Dd(heading_rad_).toRotationMatrix();
  out.resize(2, offsets_.cols());
  // Column by column, R o_c + p_L: the same operations for every team size.
  for (Eigen::Index c = 0; c < offsets_.cols(); ++c) out.col(c) = rotation * offsets_.col(c) + leader;
}

}  // namespace formbench
