#pragma once
// The shape FS holds and AF takes as its nominal configuration, for a team of any size
// (method section `shape`, docs/methods.md):
//   box   the paper's box (BoxShapeConfig: half length a, half width b), exactly 4 agents
//   ring  the agents evenly on a circle of radius ring_radius_m around the leader
//   grid  the agents on the square lattice of spacing grid_spacing_m nearest the leader
// (layouts in formbench/scene/formation_layout.hpp, which the scene generator also starts
// teams on). The box's orientation settings (world-fixed or turning with the leader) apply to
// every kind.
#include <Eigen/Dense>
#include <span>

#include "formbench/control/box_shape.hpp"
#include "formbench/core/fields.hpp"

namespace formbench {

enum class ShapeKind { kBox, kRing, kGrid };
inline std::span<const EnumChoice<ShapeKind>> enum_choices(ShapeKind) {
  static constexpr EnumChoice<ShapeKind> kChoices[] = {
      {ShapeKind::kBox, "box"}, {ShapeKind::kRing, "ring"}, {ShapeKind::kGrid, "grid"}};
  return kChoices;
}

struct FormationShapeConfig {
  ShapeKind kind = ShapeKind::kBox;
  double ring_radius_m = 0.5;   ///< ring: 8 agents sit 0.38 m apart, 16 agents 0.2 m apart
  /// grid: 0.25 m, looser than the generator's 0.2 m start grid (the tightest that fits 50
  /// agents in the arena): slots 0.08 m beyond the certificate's 0.17 m safety radius leave its
  /// pair rows slack, where at 0.2 m most neighbour rows sit near their bound (for 50 agents
  /// the certificate then takes 3x longer per step, docs/performance.md).
  double grid_spacing_m = 0.25;
  /// Throws FieldError naming the bad key.
  void validate() const { check_fields(*this); }
  template <class Archive>
  void serialize(Archive& a) {
    a.field("kind", kind);
    a.field("ring_radius_m", ring_radius_m, kPositive);
    a.field("grid_spacing_m", grid_spacing_m, kPositive);
  }
};

/// The slot offsets (2 x agents) in the shape's frame; the box's needs agents == 4. Throws
/// std::invalid_argument saying why a team does not fit the shape.
Eigen::Matrix2Xd shape_offsets(const FormationShapeConfig& shape, const BoxShapeConfig& box, int agents);

/// AF's nominal configuration r (2 x (agents + 1)): the leader at the origin, then the slots.
Eigen::Matrix2Xd shape_nominal_configuration(const FormationShapeConfig& shape,
                                             const BoxShapeConfig& box, int agents);

}  // namespace formbench
