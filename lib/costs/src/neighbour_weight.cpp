#include "formbench/costs/neighbour_weight.hpp"

#include <cmath>
#include <stdexcept>

namespace formbench {

bool chosen_per_plan(NeighbourKind kind) {
  return kind == NeighbourKind::assigned || kind == NeighbourKind::nearest;
}

void NeighbourSpec::validate() const {
  check_fields(*this);
  if (kind == NeighbourKind::within_radius && !(cutoff_width_m < radius_m))
    throw FieldError(std::vector<std::string>{"cutoff_width_m", "radius_m"},
                     "cutoff_width_m " + format_value(cutoff_width_m) + " must be below radius_m " +
                         format_value(radius_m) + " (a hard cut makes the basis function discontinuous)");
}

NeighbourWeight neighbour_weight(const NeighbourSpec& spec, double distance_m) {
  if (spec.kind != NeighbourKind::within_radius) return {1.0, 0.0};
  const double inner = spec.radius_m - spec.cutoff_width_m;
  if (distance_m <= inner) return {1.0, 0.0};
  if (distance_m >= spec.radius_m) return {0.0, 0.0};
  const double s = (spec.radius_m - distance_m) / spec.cutoff_width_m;
  const double weight = s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
  // dw/ds = 30 s^2 (1 - s)^2 and ds/dd = -1/h.
  const double one_minus_s = 1.0 - s;
  const double derivative = -30.0 * s * s * one_minus_s * one_minus_s / spec.cutoff_width_m;
  return {weight, derivative};
}

}  // namespace formbench
