#include "formbench/scene/formation_layout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace formbench {

Eigen::Matrix2Xd ring_layout(int count, double radius_m) {
  if (count < 1) throw std::invalid_argument("ring layout: needs at least 1 slot, got " + std::to_string(count));
  if (!(std::isfinite(radius_m) && radius_m > 0.0))
    throw std::invalid_argument("ring layout: ring_radius_m must be finite and > 0");
  Eigen::Matrix2Xd offsets(2, count);
  for (int k = 0; k < count; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / count;
    offsets.col(k) = radius_m * Eigen::Vector2d(std::cos(angle), std::sin(angle));
  }
  return offsets;
}

Eigen::Matrix2Xd grid_layout(int count, double spacing_m) {
  if (count < 1) throw std::invalid_argument("grid layout: needs at least 1 slot, got " + std::to_string(count));
  if (!(std::isfinite(spacing_m) && spacing_m > 0.0))
    throw std::invalid_argument("grid layout: grid_spacing_m must be finite and > 0");
  // Integer lattice points in a square big enough to hold `count` of them inside its inscribed
  // disc, sorted exactly (integer squared distance, then angle).
  const int half = static_cast<int>(std::ceil(std::sqrt(count / std::numbers::pi))) + 2;
  struct Point {
    int i, j;
    long d2;
    double angle;
  };
  std::vector<Point> points;
  for (int i = -half; i <= half; ++i)
    for (int j = -half; j <= half; ++j) {
      if (i == 0 && j == 0) continue;
      double angle = std::atan2(static_cast<double>(j), static_cast<double>(i));
      if (angle < 0.0) angle += 2.0 * std::numbers::pi;
      points.push_back({i, j, static_cast<long>(i) * i + static_cast<long>(j) * j, angle});
    }
  std::sort(points.begin(), points.end(), [](const Point& a, const Point& b) {
    return a.d2 != b.d2 ? a.d2 < b.d2 : a.angle < b.angle;
  });
  Eigen::Matrix2Xd offsets(2, count);
  for (int k = 0; k < count; ++k) offsets.col(k) = spacing_m * Eigen::Vector2d(points[k].i, points[k].j);
  return offsets;
}

double min_layout_separation_m(const Eigen::Matrix2Xd& offsets) {
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index a = 0; a < offsets.cols(); ++a) {
    best = std::min(best, offsets.col(a).norm());
    for (Eigen::Index b = a + 1; b < offsets.cols(); ++b)
      best = std::min(best, (offsets.col(a) - offsets.col(b)).norm());
  }
  return best;
}

double layout_extent_m(const Eigen::Matrix2Xd& offsets) {
  return offsets.cols() ? offsets.colwise().norm().maxCoeff() : 0.0;
}

}  // namespace formbench
