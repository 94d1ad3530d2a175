#pragma once
// The settings of the planning kinds (fp-aw, fp; configs/methods/fp-aw.yaml, fp.yaml): the
// surrogate's basis and the Adam planner, the Lyapunov controller, an optional certificate, and
// either Algorithm 1's adaptive weights (fp-aw) or static weights (fp).
#include <optional>
#include <vector>

#include "formbench/control/lyapunov_formation_controller.hpp"
#include "formbench/costs/basis_function.hpp"
#include "formbench/methods/certificate_settings.hpp"
#include "formbench/methods/method_parameters.hpp"
#include "formbench/planner/adaptive_weights.hpp"
#include "formbench/planner/formation_planner.hpp"

namespace formbench {

/// YAML section `planner`.
struct PlannerSettings {
  std::vector<BasisSpec> basis;  ///< required, at least one
  FormationPlannerConfig planner;
  int replan_every_steps = 1;    ///< plan (and run Algorithm 1) every k-th step
  /// Diagnostic, 0 = off: every plan is also made from the same start with this fixed count of
  /// Adam steps (no early stop), and the trace gets the two plans' distance and surrogate gap.
  /// It does not change the plan the robots follow; it doubles the planner's cost or more.
  int convergence_probe_iterations = 0;
  /// Throws FieldError naming the key.
  void validate() const;
  template <class Archive>
  void serialize(Archive& a) {
    a.field("basis", basis);
    a.inline_fields(planner);  // adam, arena_margin_m
    a.field("replan_every_steps", replan_every_steps, ValueRange::between(1, 100000));
    a.field("convergence_probe_iterations", convergence_probe_iterations,
            ValueRange::between(0, 100000).because("0: off"));
  }
};

struct PlanningParameters : MethodParameters {
  PlannerSettings planner;
  LyapunovControllerConfig controller;
  CertificateSettings certificate;
  /// fp-aw: Algorithm 1's settings and the initial weights (nullopt = uniform 1/N).
  AdaptiveWeightsConfig adaptive;
  std::optional<std::vector<double>> initial_weights;
  /// fp: the weights (nullopt = one uniform draw on the simplex per trial).
  std::optional<std::vector<double>> static_weights;
};

}  // namespace formbench
