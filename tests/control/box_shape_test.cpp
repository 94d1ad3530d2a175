// Box shape: corner order and placement, heading from the leader's velocity (smoothing, hold,
// wrap-around), defaults against the barrier safety radius.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "formbench/control/box_shape.hpp"
#include "formbench/core/random.hpp"
#include "config_validation.hpp"

namespace formbench {

TEST_CASE("world-fixed box: slots FL FR RR RL around the leader", "[control][box]") {
  BoxShapeConfig config;
  config.half_length_m = 0.3;
  config.half_width_m = 0.2;
  BoxShape box(config, 1.0);  // a start heading is ignored when world-fixed
  CHECK(box.heading_rad() == 0.0);
  const Vec2 leader(0.5, -0.25);
  box.update_heading(Vec2(0.0, 0.1), 0.033);
  const auto slots = box.slots(leader);
  CHECK((slots.col(0) - Vec2(0.8, -0.05)).norm() < 1e-15);   // FL
  CHECK((slots.col(1) - Vec2(0.8, -0.45)).norm() < 1e-15);   // FR
  CHECK((slots.col(2) - Vec2(0.2, -0.45)).norm() < 1e-15);   // RR
  CHECK((slots.col(3) - Vec2(0.2, -0.05)).norm() < 1e-15);   // RL
  const auto nominal = box_nominal_configuration(config);
  CHECK(nominal.col(0).norm() == 0.0);
  CHECK((nominal.rightCols<4>() - box_corner_offsets(config)).norm() == 0.0);
}

TEST_CASE("leader-heading box rotates with the direction of travel", "[control][box]") {
  BoxShapeConfig config;
  config.orientation = BoxOrientation::kLeaderHeading;
  config.heading_time_constant_s = 0.0;
  config.half_length_m = 0.3;
  config.half_width_m = 0.2;
  BoxShape box(config);
  box.update_heading(Vec2(0.0, 0.1), 0.033);  // travelling +y: front = +y, left = -x
  CHECK(box.heading_rad() == Approx(std::numbers::pi / 2));
  const auto slots = box.slots(Vec2::Zero());
  CHECK((slots.col(0) - Vec2(-0.2, 0.3)).norm() < 1e-12);   // FL
  CHECK((slots.col(1) - Vec2(0.2, 0.3)).norm() < 1e-12);    // FR
  CHECK((slots.col(2) - Vec2(0.2, -0.3)).norm() < 1e-12);   // RR
  CHECK((slots.col(3) - Vec2(-0.2, -0.3)).norm() < 1e-12);  // RL
  // Distances are preserved by the rotation for any heading.
  Rng rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    box.update_heading(Vec2(rng.uniform(-1, 1), rng.uniform(-1, 1)), 0.033);
    const auto rotated = box.slots(Vec2(0.1, 0.1));
    CHECK((rotated.col(0) - rotated.col(2)).norm() == Approx(2.0 * std::hypot(0.3, 0.2)));
    CHECK((rotated.col(0) - rotated.col(1)).norm() == Approx(0.4));
    CHECK((rotated.col(1) - rotated.col(2)).norm() == Approx(0.6));
  }
}

TEST_CASE("heading is held at low speed and smoothed as a first-order lag the short way round", "[control][box]") {
  BoxShapeConfig config;
  config.orientation = BoxOrientation::kLeaderHeading;
  config.heading_time_constant_s = 0.5;
  const double start = std::numbers::pi - 0.1;
  BoxShape box(config, start);
  box.update_heading(Vec2(1e-4, -1e-4), 0.033);  // below heading_min_speed_m_s
  CHECK(box.heading_rad() == Approx(start));
  // Target just across the +-pi cut: -pi + 0.1, 0.2 rad away the short way.
  const double target = -std::numbers::pi + 0.1;
  const Vec2 v = 0.1 * Vec2(std::cos(target), std::sin(target));
  double gap = 0.2;
  for (int step = 0; step < 100; ++step) {
    box.update_heading(v, 0.033);
    gap *= std::exp(-0.033 / 0.5);
    const double remaining = std::remainder(target - box.heading_rad(), 2.0 * std::numbers::pi);
    REQUIRE(remaining == Approx(gap).margin(1e-12));
  }
  CHECK(std::abs(box.heading_rad()) <= std::numbers::pi);
}

TEST_CASE("box defaults clear the 0.17 m barrier radius", "[control][box]") {
  const BoxShapeConfig config;
  CHECK(config.orientation == BoxOrientation::kWorldFixed);
  CHECK(config.min_slot_separation_m() == Approx(std::hypot(0.25, 0.25)));
  CHECK(config.min_slot_separation_m() > 0.17);
  const auto slots = BoxShape(config).slots(Vec2::Zero());
  double closest = 1e9;
  for (int i = 0; i < 4; ++i) {
    closest = std::min(closest, slots.col(i).norm());
    for (int j = i + 1; j < 4; ++j) closest = std::min(closest, (slots.col(i) - slots.col(j)).norm());
  }
  CHECK(closest == Approx(config.min_slot_separation_m()));
}

TEST_CASE("box config validation and orientation names", "[control][box]") {
  CHECK_THAT(validation_message(defaults_with(&BoxShapeConfig::half_width_m, 0.0)), Catch::Contains("half_width_m"));
  CHECK_THAT(validation_message(defaults_with(&BoxShapeConfig::half_length_m, -0.1)), Catch::Contains("half_length_m"));
  const BoxShapeConfig config = defaults_with(&BoxShapeConfig::heading_time_constant_s, -1.0);
  CHECK_THAT(validation_message(config), Catch::Contains("heading_time_constant_s"));
  CHECK_THROWS_AS(BoxShape(config), std::invalid_argument);
  CHECK(enum_names<BoxOrientation>() == std::vector<std::string>{"world_fixed", "leader_heading"});
  BoxShape box{BoxShapeConfig{}};
  CHECK_THROWS_AS(box.update_heading(Vec2(1, 0), 0.0), std::invalid_argument);
}

}  // namespace formbench
