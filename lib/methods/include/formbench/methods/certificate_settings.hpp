#pragma once
// CertificateSettings: YAML section `barrier_certificate` of any method: whether the barrier
// certificate filters the commands, which rows it has, and what an infeasible QP does to the run.
#include "formbench/core/fields.hpp"
#include "formbench/sim/barrier_certificate.hpp"

namespace formbench {

struct CertificateSettings {
  bool enabled = false;             ///< planners: off (avoidance is the planner's job); FS, AF: on
  bool obstacle_rows = true;        ///< rows keeping look-ahead points off the obstacles
  bool fail_on_infeasible = false;  ///< fail the run instead of applying on_infeasible
  BarrierCertificateConfig certificate;
  void validate() const { check_fields(*this); }
  template <class Archive>
  void serialize(Archive& a) {
    a.field("enabled", enabled);
    a.inline_fields(certificate);
    a.field("obstacle_rows", obstacle_rows);
    a.field("fail_on_infeasible", fail_on_infeasible);
  }
};

}  // namespace formbench
