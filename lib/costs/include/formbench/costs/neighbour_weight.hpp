#pragma once
// Neighbour sets N_i of the basis functions, eqs. (surr_protection_cost), (surr_obstacle_cost),
// (surr_agent_avoidance_cost). The paper leaves N_i open. Two choices:
//   all:           every entity of the kind is a neighbour (w = 1);
//   within_radius: entity k counts with the weight w(d_ik) of its distance d_ik, where
//                  w(d) = 1 for d <= r - h, 0 for d >= r, and in between the C2 "smootherstep"
//                  w = s^3 (10 - 15 s + 6 s^2), s = (r - d) / h.
// A hard cut (h = 0) would make the basis function jump when an entity crosses the radius, which
// breaks Adam's gradient steps and Theorem 1's C1 assumption, so h > 0 is required; h < r keeps
// w flat near d = 0, where the direction of d is undefined.
#include <string>
#include "formbench/core/fields.hpp"

namespace formbench {

enum class NeighbourKind { all, within_radius };

std::string to_string(NeighbourKind kind);
/// Throws std::invalid_argument listing the known kinds.
NeighbourKind neighbour_kind_from_string(const std::string& text);
inline std::span<const EnumChoice<NeighbourKind>> enum_choices(NeighbourKind) {
  static constexpr EnumChoice<NeighbourKind> kChoices[] = {{NeighbourKind::all, "all"},
                                                           {NeighbourKind::within_radius, "within_radius"}};
  return kChoices;
}

struct NeighbourSpec {
  NeighbourKind kind = NeighbourKind::all;
  double radius_m = 0.6;          ///< r: entities farther than this do not count (within_radius)
  double cutoff_width_m = 0.2;    ///< h: the weight falls from 1 at r - h to 0 at r
  /// Throws std::invalid_argument when, for within_radius, not 0 < h < r (finite).
  void validate() const;
  template <class Archive>
  void serialize(Archive& a) {
    a.field("kind", kind);
    a.field("radius_m", radius_m);
    a.field("cutoff_width_m", cutoff_width_m);
  }
};

/// The weight w(d) of a neighbour at distance d >= 0 [m] and dw/dd (0 for kind all).
struct NeighbourWeight {
  double weight = 1.0;
  double derivative_per_m = 0.0;
};
NeighbourWeight neighbour_weight(const NeighbourSpec& spec, double distance_m);

}  // namespace formbench
