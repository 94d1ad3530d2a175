// Ring and grid layouts (formation_layout.hpp): counts, order, spacing and bad arguments.
#include <catch2/catch.hpp>

#include "formbench/scene/formation_layout.hpp"

using namespace formbench;

TEST_CASE("the grid layout takes the lattice points nearest the leader, nearest first", "[scene][layout]") {
  const Eigen::Matrix2Xd g = grid_layout(8, 0.2);
  // The four neighbours at s, counter-clockwise from +x, then the four diagonals at s sqrt 2.
  const double expected[8][2] = {{0.2, 0}, {0, 0.2}, {-0.2, 0}, {0, -0.2}, {0.2, 0.2}, {-0.2, 0.2}, {-0.2, -0.2}, {0.2, -0.2}};
  for (int k = 0; k < 8; ++k) {
    INFO("slot " << k);
    CHECK(g(0, k) == Approx(expected[k][0]).margin(1e-15));
    CHECK(g(1, k) == Approx(expected[k][1]).margin(1e-15));
  }
  for (int n : {1, 2, 20, 50, 200}) {
    const Eigen::Matrix2Xd layout = grid_layout(n, 0.2);
    CHECK(layout.cols() == n);
    CHECK(min_layout_separation_m(layout) == Approx(0.2));
    for (Eigen::Index k = 1; k < n; ++k) CHECK(layout.col(k).norm() >= layout.col(k - 1).norm() - 1e-12);
  }
  CHECK(layout_extent_m(grid_layout(50, 0.2)) < 0.85);
  CHECK_THROWS_AS(grid_layout(0, 0.2), std::invalid_argument);
  CHECK_THROWS_AS(grid_layout(3, 0.0), std::invalid_argument);
}

TEST_CASE("the ring layout spreads the slots evenly on the circle", "[scene][layout]") {
  const Eigen::Matrix2Xd r = ring_layout(6, 0.5);
  for (Eigen::Index k = 0; k < 6; ++k) CHECK(r.col(k).norm() == Approx(0.5));
  CHECK(min_layout_separation_m(r) == Approx(0.5));  // a hexagon's side equals its radius
  CHECK(min_layout_separation_m(ring_layout(50, 0.5)) == Approx(2 * 0.5 * std::sin(3.14159265358979 / 50)));
  CHECK_THROWS_AS(ring_layout(4, -1.0), std::invalid_argument);
}
