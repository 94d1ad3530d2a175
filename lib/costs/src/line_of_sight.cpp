#include "formbench/costs/line_of_sight.hpp"

#include <cmath>

namespace formbench {

double line_of_sight(const Vec2& a, const Vec2& b, double epsilon_m) {
  const double eps2 = epsilon_m * epsilon_m;
  const double denominator = std::sqrt((a.squaredNorm() + eps2) * (b.squaredNorm() + eps2));
  if (denominator == 0.0) return 0.0;
  return a.dot(b) / denominator;
}

double line_of_sight_with_gradient(const Vec2& a, const Vec2& b, double epsilon_m, Vec2& d_a,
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
