// Wheel saturation, unicycle step, look-ahead maps (v1, docs/design/robotarium.md sections 1-2).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "formbench/core/random.hpp"
#include "formbench/sim/lookahead.hpp"
#include "formbench/sim/unicycle.hpp"
#include "formbench/sim/unicycle_sim.hpp"

namespace formbench {

TEST_CASE("v1 wheel saturation worked examples (l = 0.105)", "[sim][unicycle]") {
  const RobotariumConstants c;
  REQUIRE(c.base_length_m == 0.105);
  SECTION("(0.2, 1.0): right wheel 15.78 clipped, left 9.22 kept") {
    const Eigen::Vector2d wheels = wheel_speeds({0.2, 1.0}, c);
    CHECK(wheels[0] == Approx(9.21875).epsilon(1e-12));
    CHECK(wheels[1] == Approx(15.78125).epsilon(1e-12));
    const Eigen::Vector2d vw = saturate_wheels({0.2, 1.0}, c);
    CHECK(vw[0] == Approx(0.17375).epsilon(1e-12));  // 0.008 (9.21875 + 12.5)
    CHECK(vw[1] == Approx(0.5).epsilon(1e-12));      // (0.016 / 0.105)(12.5 - 9.21875)
    CHECK(exceeds_actuator_limits({0.2, 1.0}, c));
  }
  SECTION("(0, 5): both wheels clipped, turning rate 2 r wmax / l") {
    const Eigen::Vector2d vw = saturate_wheels({0.0, 5.0}, c);
    CHECK(vw[0] == Approx(0.0).margin(1e-15));
    CHECK(vw[1] == Approx(2.0 * 0.016 * 12.5 / 0.105).epsilon(1e-12));  // 3.8095 rad/s
  }
  SECTION("(0.3, 0): straight line capped at r wmax = 0.2 m/s") {
    const Eigen::Vector2d vw = saturate_wheels({0.3, 0.0}, c);
    CHECK(vw[0] == Approx(0.2).epsilon(1e-12));
    CHECK(vw[1] == Approx(0.0).margin(1e-15));
  }
  SECTION("a command within the limits is unchanged; a wheel exactly at the limit is kept") {
    const Eigen::Vector2d inside(0.1, 0.5);
    CHECK((saturate_wheels(inside, c) - inside).norm() < 1e-15);
    CHECK_FALSE(exceeds_actuator_limits(inside, c));
    const Eigen::Vector2d at_limit(0.2, 0.0);  // both wheels exactly 12.5
    CHECK(wheel_speeds(at_limit, c)[0] == 12.5);
    CHECK_FALSE(exceeds_actuator_limits(at_limit, c));
    CHECK((saturate_wheels(at_limit, c) - at_limit).norm() < 1e-15);
  }
  SECTION("backwards: (-0.25, 0.4)") {
    // wl = (-0.5 - 0.042)/0.032 = -16.9375 -> -12.5; wr = (-0.5 + 0.042)/0.032 = -14.3125 -> -12.5.
    const Eigen::Vector2d vw = saturate_wheels({-0.25, 0.4}, c);
    CHECK(vw[0] == Approx(-0.2).epsilon(1e-12));
    CHECK(vw[1] == Approx(0.0).margin(1e-14));
  }
}

TEST_CASE("wheel map round trip", "[sim][unicycle]") {
  const RobotariumConstants c;
  Rng rng(11);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector2d vw(rng.uniform(-0.5, 0.5), rng.uniform(-8.0, 8.0));
    CHECK((unicycle_from_wheels(wheel_speeds(vw, c), c) - vw).norm() < 1e-12);
    const Eigen::Vector2d s = saturate_wheels(vw, c);
    CHECK(wheel_speeds(s, c).cwiseAbs().maxCoeff() <= c.max_wheel_speed_rad_s + 1e-12);
  }
}

TEST_CASE("unicycle step: clip, Euler with the old heading, wrap", "[sim][unicycle]") {
  const RobotariumConstants c;
  Eigen::Matrix3Xd poses(3, 2);
  poses.col(0) << 0.1, -0.2, 0.3;
  poses.col(1) << 0.0, 0.0, std::numbers::pi - 0.01;
  Eigen::Matrix2Xd commands(2, 2);
  commands.col(0) << 0.1, 1.0;
  commands.col(1) << 0.05, 1.0;
  step_unicycles(poses, commands, c);
  CHECK(poses(0, 0) == Approx(0.1 + 0.033 * 0.1 * std::cos(0.3)).epsilon(1e-14));
  CHECK(poses(1, 0) == Approx(-0.2 + 0.033 * 0.1 * std::sin(0.3)).epsilon(1e-14));
  CHECK(poses(2, 0) == Approx(0.333).epsilon(1e-14));
  // pi - 0.01 + 0.033 wraps to -pi + 0.023.
  CHECK(poses(2, 1) == Approx(-std::numbers::pi + 0.023).epsilon(1e-12));
  Eigen::Matrix2Xd wrong(2, 1);
  CHECK_THROWS_AS(step_unicycles(poses, wrong, c), std::invalid_argument);
}

TEST_CASE("look-ahead maps: SI -> (v, w) inverts (v, w) -> SI where w is not clamped", "[sim][lookahead]") {
  Rng rng(3);
  const double d = 0.05;
  Eigen::Matrix3Xd poses(3, 50);
  Eigen::Matrix2Xd vw(2, 50), si, back;
  for (int i = 0; i < 50; ++i) {
    poses.col(i) << rng.uniform(-1.5, 1.5), rng.uniform(-1, 1), rng.uniform(-3.1, 3.1);
    vw.col(i) << rng.uniform(-0.2, 0.2), rng.uniform(-3.0, 3.0);
  }
  unicycle_to_si(poses, vw, d, si);
  si_to_unicycle(poses, si, d, std::numbers::pi, back);
  CHECK((back - vw).cwiseAbs().maxCoeff() < 1e-12);
  // The look-ahead point moves with the SI velocity: finite-difference check along (v, w).
  Eigen::Matrix2Xd p0, p1;
  lookahead_points(poses, d, p0);
  Eigen::Matrix3Xd moved = poses;
  const double eps = 1e-7;
  moved.row(0) += eps * (vw.row(0).array() * poses.row(2).array().cos()).matrix();
  moved.row(1) += eps * (vw.row(0).array() * poses.row(2).array().sin()).matrix();
  moved.row(2) += eps * vw.row(1);
  lookahead_points(moved, d, p1);
  CHECK(((p1 - p0) / eps - si).cwiseAbs().maxCoeff() < 1e-6);
  // v1 clamps w to +-limit.
  Eigen::Matrix3Xd pose(3, 1);
  pose << 0.0, 0.0, 0.0;
  Eigen::Matrix2Xd sideways(2, 1), out;
  sideways << 0.0, 0.2;  // w = 0.2 / 0.05 = 4 > pi
  si_to_unicycle(pose, sideways, d, std::numbers::pi, out);
  CHECK(out(0, 0) == Approx(0.0).margin(1e-15));
  CHECK(out(1, 0) == std::numbers::pi);
}

TEST_CASE("UnicycleSim checks before it steps", "[sim][unicycle]") {
  Eigen::Matrix3Xd poses(3, 1);
  poses << 1.59, 0.0, 0.0;
  UnicycleSim sim(poses);
  Eigen::Matrix2Xd command(2, 1);
  command << 0.3, 0.0;  // wheels 18.75: actuator violation, clipped to 0.2 m/s
  sim.step(command);
  CHECK(sim.steps() == 1);
  CHECK(sim.poses()(0, 0) == Approx(1.59 + 0.033 * 0.2).epsilon(1e-14));
  CHECK(sim.safety().counts().boundary == 0);  // checked at x = 1.59, before the step
  CHECK(sim.safety().counts().actuator == 1);
  sim.step(command);  // checked at x = 1.5966: inside
  CHECK(sim.safety().counts().boundary == 0);
  CHECK(sim.poses()(0, 0) > 1.6);
  sim.step(command);  // checked at x = 1.6032: outside
  CHECK(sim.safety().counts().boundary == 1);
  CHECK(sim.safety().counts().actuator == 3);
}

}  // namespace formbench
