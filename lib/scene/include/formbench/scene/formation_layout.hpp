#pragma once
// Slot layouts of a team around its leader (the leader at the origin), shared by the scene
// generator (where agents start) and the FS / AF shapes (where they are held):
//   ring  M slots evenly on a circle of radius R, slot k at angle 2 pi k / M
//   grid  the M points of the square lattice of spacing s nearest the origin (the origin, the
//         leader's cell, excluded), ordered by distance, then by angle from +x counter-clockwise
// The grid packs a large team tightly: 50 agents at s = 0.2 m reach 0.82 m from the leader,
// where a ring with neighbours 0.2 m apart would need a radius of 1.6 m.
#include <Eigen/Dense>

namespace formbench {

/// 2 x count offsets; throws std::invalid_argument for count < 1 or a radius that is not > 0.
Eigen::Matrix2Xd ring_layout(int count, double radius_m);
/// 2 x count offsets; throws std::invalid_argument for count < 1 or a spacing that is not > 0.
Eigen::Matrix2Xd grid_layout(int count, double spacing_m);

/// The smallest distance between two slots or between a slot and the leader (the origin) [m].
double min_layout_separation_m(const Eigen::Matrix2Xd& offsets);
/// The largest distance of a slot from the leader [m] (0 for no slots).
double layout_extent_m(const Eigen::Matrix2Xd& offsets);

}  // namespace formbench
