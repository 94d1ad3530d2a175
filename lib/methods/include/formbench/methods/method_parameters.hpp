#pragma once
// MethodParameters: the typed settings of one formation system. Each kind of the method registry
// (method_registry.hpp) derives its own struct with its own field list; what every kind has in
// common is here.
#include <memory>

#include "formbench/core/fields.hpp"

namespace formbench {

/// Test-only switches that make a run fail on purpose (docs/reliability.md); all off by default.
struct FaultInjection {
  int nan_basis_at_step = -1;        ///< a basis value becomes NaN at this step
  int throw_at_step = -1;            ///< the method throws at this step
  int infeasible_certificate_at_step = -1;  ///< the certificate gets contradictory rows
  bool any() const {
    return nan_basis_at_step >= 0 || throw_at_step >= 0 || infeasible_certificate_at_step >= 0;
  }
  /// Throws FieldError naming the bad key.
  void validate() const { check_fields(*this); }
  template <class Archive>
  void serialize(Archive& a) {
    constexpr ValueRange kStep = ValueRange::at_least(-1).because("a step >= 0, or -1 for never");
    a.field("nan_basis_at_step", nan_basis_at_step, kStep);
    a.field("throw_at_step", throw_at_step, kStep);
    a.field("infeasible_certificate_at_step", infeasible_certificate_at_step, kStep);
  }
};

struct MethodParameters {
  virtual ~MethodParameters() = default;
  FaultInjection faults;
};

}  // namespace formbench
