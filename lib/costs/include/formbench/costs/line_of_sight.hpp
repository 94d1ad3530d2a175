#pragma once
// Line of sight, eq. (cos_theta): los(a, b) = a^T b / (|a|_2 |b|_2) = cos(theta_ab).
//
// The cosine is undefined when a or b is zero (an agent on a threat or on the payload), and its
// gradient grows like 1/|a| near there. We therefore evaluate the smoothed form
//     los_eps(a, b) = a^T b / (n_eps(a) n_eps(b)),   n_eps(v) = sqrt(|v|^2 + eps^2),
// which is C-infinity for eps > 0, equals the cosine up to a relative error of about
// eps^2 / (2 min(|a|,|b|)^2), and goes smoothly to 0 (the "no information" value) as a or b
// shrinks. With eps = 0 it is the exact cosine, defined as 0 when a or b is exactly zero.
// The true costs use eps = 0 by default (exact, value only); the basis functions use eps > 0.
#include <cmath>

#include "formbench/scene/scene.hpp"

namespace formbench {

/// Default smoothing length for the basis functions [m]: 1 mm, far below the robot radius. Each
/// vector at least 0.055 m long (the robot radius) shifts los_eps from the cosine by at most
/// eps^2 / (2 |v|^2) = 1.7e-4 relative (4e-5 at 0.11 m, one robot diameter), while the gradient
/// stays bounded by about 1/eps.
inline constexpr double kDefaultLosEpsilonM = 1e-3;

/// los_eps(a, b) as above; epsilon_m >= 0. Returns 0 when the denominator is exactly 0.
/// (Inline: the planner calls it for every agent and threat in every Adam iteration.)
inline double line_of_sight(const Vec2& a, const Vec2& b, double epsilon_m = 0.0) {
  const double eps2 = epsilon_m * epsilon_m;
  const double denominator = std::sqrt((a.squaredNorm() + eps2) * (b.squaredNorm() + eps2));
  if (denominator == 0.0) return 0.0;
  return a.dot(b) / denominator;
}

/// los_eps(a, b) and its partial derivatives d los / d a and d los / d b. Requires epsilon_m > 0
/// or both a and b nonzero; at an exactly zero denominator it returns 0 with zero derivatives.
/// (Always inlined: GCC's -O2 heuristics kept it a call, ~7% of an FP-AW step.)
[[gnu::always_inline]] inline double line_of_sight_with_gradient(const Vec2& a, const Vec2& b, double epsilon_m, Vec2& d_a,
                                          Vec2& d_b) {
  const double eps2 = epsilon_m * epsilon_m;
  const double na2 = a.squaredNorm() + eps2;
  const double nb2 = b.squaredNorm() + eps2;
  const double denominator = std::sqrt(na2 * nb2);
  if (denominator == 0.0) {
    d_a.setZero();
    d_b.setZero();
    return 0.0;
  }
  const double los = a.dot(b) / denominator;
  // d/da [a.b / (na nb)] = b / (na nb) - los a / na^2, and symmetrically for b.
  d_a = b / denominator - (los / na2) * a;
  d_b = a / denominator - (los / nb2) * b;
  return los;
}

}  // namespace formbench
