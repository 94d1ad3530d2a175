#pragma once
// Neighbour sets N_i of the basis functions, eqs. (surr_protection_cost), (surr_obstacle_cost),
// (surr_agent_avoidance_cost). The paper leaves N_i open; the readings (docs/notes/readings.md):
//   all:           every entity of the kind is a neighbour (w = 1);
//   within_radius: entity k counts with the weight w(d_ik) of its distance d_ik, where
//                  w(d) = 1 for d <= r - h, 0 for d >= r, and in between the C2 "smootherstep"
//                  w = s^3 (10 - 15 s + 6 s^2), s = (r - d) / h;
//   assigned:      each entity belongs to one agent by a min-cost assignment, and
//   nearest:       each agent's k nearest entities, both chosen once per plan from the agents'
//                  positions and fixed during Adam's iterations (neighbour_selection.hpp), w = 1.
// A hard cut (h = 0) would make the basis function jump when an entity crosses the radius, which
// breaks Adam's gradient steps and Theorem 1's C1 assumption, so h > 0 is required; h < r keeps
// w flat near d = 0, where the direction of d is undefined.
#include <string>
#include <vector>

#include "formbench/core/fields.hpp"

namespace formbench {

enum class NeighbourKind { all, within_radius, assigned, nearest };
/// True for the kinds whose sets are chosen from the positions before each plan (assigned,
/// nearest): their basis functions must be prepared (BasisFunction::prepare).
bool chosen_per_plan(NeighbourKind kind);
inline std::span<const EnumChoice<NeighbourKind>> enum_choices(NeighbourKind) {
  static constexpr EnumChoice<NeighbourKind> kChoices[] = {{NeighbourKind::all, "all"},
                                                           {NeighbourKind::within_radius, "within_radius"},
                                                           {NeighbourKind::assigned, "assigned"},
                                                           {NeighbourKind::nearest, "nearest"}};
  return kChoices;
}

struct NeighbourSpec {
  NeighbourKind kind = NeighbourKind::all;
  double radius_m = 0.6;          ///< r: entities farther than this do not count (within_radius)
  double cutoff_width_m = 0.2;    ///< h: the weight falls from 1 at r - h to 0 at r
  int nearest_count = 1;          ///< k: entities per agent (nearest)
  /// Margin a new choice must win by to replace the current one (assigned, nearest), in the
  /// units of the selection cost: metres for distances, cosine units for protection's
  /// line-of-sight cost (docs/notes/readings.md).
  double hysteresis = 0.05;
  /// Throws FieldError naming the key: the ranges below, and for within_radius h < r.
  void validate() const;
  template <class Archive>
  void serialize(Archive& a) {
    a.field("kind", kind);
    a.field("radius_m", radius_m, kPositive);
    a.field("cutoff_width_m", cutoff_width_m, kPositive);
    // The newer readings' keys are read only where they apply, so configs without them
    // resolve (and digest) exactly as before.
    if (kind == NeighbourKind::nearest) a.field("k", nearest_count, ValueRange::between(1, 1000));
    if (chosen_per_plan(kind)) a.field("hysteresis", hysteresis, kNonNegative);
  }
};

/// The weight w(d) of a neighbour at distance d >= 0 [m] and dw/dd (w = 1, w' = 0 for every
/// kind but within_radius: for assigned and nearest, membership is the selection's).
struct NeighbourWeight {
  double weight = 1.0;
  double derivative_per_m = 0.0;
};
NeighbourWeight neighbour_weight(const NeighbourSpec& spec, double distance_m);

}  // namespace formbench
