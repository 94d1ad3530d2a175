#include "formbench/control/formation_shape.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "formbench/scene/formation_layout.hpp"

namespace formbench {

Eigen::Matrix2Xd shape_offsets(const FormationShapeConfig& shape, const BoxShapeConfig& box, int agents) {
  if (agents < 1) throw std::invalid_argument("shape: needs at least 1 agent, got " + std::to_string(agents));
  switch (shape.kind) {
    case ShapeKind::kBox:
      if (agents != kBoxCorners)
        throw std::invalid_argument("the box shape needs exactly 4 agents, the scene has " + std::to_string(agents) +
                                    " (set shape.kind to ring or grid for other team sizes)");
      return box_corner_offsets(box);
    case ShapeKind::kRing: return ring_layout(agents, shape.ring_radius_m);
    case ShapeKind::kGrid: return grid_layout(agents, shape.grid_spacing_m);
  }
  throw std::logic_error("shape kind without offsets");
}

Eigen::Matrix2Xd shape_nominal_configuration(const FormationShapeConfig& shape, const BoxShapeConfig& box,
                                             int agents) {
  const Eigen::Matrix2Xd offsets = shape_offsets(shape, box, agents);
  Eigen::Matrix2Xd nominal(2, agents + 1);
  nominal.col(0).setZero();
  nominal.rightCols(agents) = offsets;
  return nominal;
}

}  // namespace formbench
