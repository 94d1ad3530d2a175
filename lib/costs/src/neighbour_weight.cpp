#include "formbench/costs/neighbour_weight.hpp"

#include <cmath>
#include <stdexcept>

namespace formbench {

std::string to_string(NeighbourKind kind) {
  return enum_name(kind);
}

const std::vector<std::string>& neighbour_kind_names() {
  static const std::vector<std::string> names = enum_names<NeighbourKind>();
  return names;
}

NeighbourKind neighbour_kind_from_string(const std::string& text) {
  NeighbourKind kind{};
  if (enum_from_name(text, kind)) return kind;
  std::string known;
  for (const std::string& n : enum_names<NeighbourKind>()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown neighbour set '" + text + "'; known: " + known);
}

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
