// Line of sight, eq. (cos_theta): exact values, the epsilon guard, and the analytic gradient
// against central finite differences.
#include <catch2/catch.hpp>
#include <cmath>

#include "formbench/core/random.hpp"
#include "formbench/costs/line_of_sight.hpp"

using formbench::line_of_sight;
using formbench::line_of_sight_with_gradient;
using formbench::Vec2;

namespace {
// Draws x then y (argument evaluation order is unspecified, so never draw inside one call).
Vec2 random_normal_vec(formbench::Rng& rng, double scale) {
  const double x = rng.normal();
  const double y = rng.normal();
  return scale * Vec2(x, y);
}
}  // namespace

TEST_CASE("line_of_sight is the cosine of the angle between the vectors", "[los]") {
  CHECK(line_of_sight(Vec2(1, 0), Vec2(3, 0)) == Approx(1.0));
  CHECK(line_of_sight(Vec2(1, 0), Vec2(-2, 0)) == Approx(-1.0));
  CHECK(line_of_sight(Vec2(1, 0), Vec2(0, 5)) == Approx(0.0).margin(1e-15));
  CHECK(line_of_sight(Vec2(1, 1), Vec2(0, 2)) == Approx(std::sqrt(0.5)));
  CHECK(line_of_sight(Vec2(2, 0), Vec2(std::cos(2.0), std::sin(2.0))) == Approx(std::cos(2.0)));
}

TEST_CASE("line_of_sight guards a zero vector", "[los]") {
  // Exact form: 0 at a zero vector instead of NaN.
  CHECK(line_of_sight(Vec2(0, 0), Vec2(1, 0)) == 0.0);
  CHECK(line_of_sight(Vec2(1, 0), Vec2(0, 0)) == 0.0);
  Vec2 d_a, d_b;
  CHECK(line_of_sight_with_gradient(Vec2(0, 0), Vec2(0, 0), 0.0, d_a, d_b) == 0.0);
  CHECK(d_a.isZero());
  CHECK(d_b.isZero());
  // Smoothed form: shrinks continuously to 0 as one vector shrinks; never exceeds |cos|.
  const double eps = 1e-3;
  double previous = 1.0;
  for (double length : {1.0, 1e-2, 1e-3, 1e-4, 1e-6, 0.0}) {
    const double los = line_of_sight(Vec2(length, 0), Vec2(1, 0), eps);
    CHECK(los <= previous);
    CHECK(los >= 0.0);
    previous = los;
  }
  CHECK(previous == 0.0);
  // Away from zero it matches the cosine to about eps^2 / (2 |a|^2).
  const Vec2 a(0.055, 0.0), b(0.3, 0.4);
  const double exact = line_of_sight(a, b);
  CHECK(std::abs(line_of_sight(a, b, eps) - exact) <= 0.5 * eps * eps / a.squaredNorm() + 1e-12);
}

TEST_CASE("line_of_sight gradient matches central differences", "[los]") {
  formbench::Rng rng(20240501);
  const double h = 1e-6;
  double max_error = 0.0;
  for (int trial = 0; trial < 500; ++trial) {
    const double scale = std::pow(10.0, rng.uniform(-2.5, 0.5));
    const Vec2 a = random_normal_vec(rng, scale);
    const Vec2 b = random_normal_vec(rng, 1.0);
    const double eps = trial % 2 == 0 ? 1e-3 : 1e-2;
    Vec2 d_a, d_b;
    const double los = line_of_sight_with_gradient(a, b, eps, d_a, d_b);
    REQUIRE(los == line_of_sight(a, b, eps));
    Vec2 fd_a, fd_b;
    for (int k = 0; k < 2; ++k) {
      Vec2 step = Vec2::Zero();
      step(k) = h;
      fd_a(k) = (line_of_sight(a + step, b, eps) - line_of_sight(a - step, b, eps)) / (2 * h);
      fd_b(k) = (line_of_sight(a, b + step, eps) - line_of_sight(a, b - step, eps)) / (2 * h);
    }
    const double scale_a = std::max(fd_a.norm(), 1e-3);
    const double scale_b = std::max(fd_b.norm(), 1e-3);
    max_error = std::max({max_error, (d_a - fd_a).norm() / scale_a, (d_b - fd_b).norm() / scale_b});
  }
  INFO("max relative gradient error " << max_error);
  CHECK(max_error < 1e-5);
}
