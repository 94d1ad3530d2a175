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

/// YAML section `adaptive_weights` (fp-aw): Algorithm 1's settings, flat, and `initial_weights`.
struct AdaptiveWeightsSection {
  AdaptiveWeightsConfig& config;
  std::optional<std::vector<double>>& initial_weights;
  void validate() const { config.validate(); }
  template <class Archive>
  void serialize(Archive& a) {
    a.inline_fields(config);
    a.field("initial_weights", initial_weights, "uniform");
  }
};

/// YAML section `static_weights` (fp).
struct StaticWeightsSection {
  std::optional<std::vector<double>>& weights;
  template <class Archive>
  void serialize(Archive& a) {
    a.field("weights", weights, "uniform_simplex");
  }
};

struct PlanningParameters : MethodParameters {
  bool adaptive_kind = false;  ///< fp-aw (set by the kind, not a key): which weights section it has
  PlannerSettings planner;
  LyapunovControllerConfig controller;
  CertificateSettings certificate;
  /// fp-aw: Algorithm 1's settings and the initial weights (nullopt = uniform 1/N).
  AdaptiveWeightsConfig adaptive;
  std::optional<std::vector<double>> initial_weights;
  /// fp: the weights (nullopt = one uniform draw on the simplex per trial).
  std::optional<std::vector<double>> static_weights;

  /// The kind's sections of the method document. The weights' count, sign and sum, and the fit's
  /// checks that need the basis count, are checked where the kind reads them (planning_method.cpp).
  template <class Archive>
  void serialize(Archive& a) {
    a.required_field("planner", planner);
    if (adaptive_kind) {
      AdaptiveWeightsSection section{adaptive, initial_weights};
      a.field("adaptive_weights", section);
    } else {
      StaticWeightsSection section{static_weights};
      a.field("static_weights", section);
    }
    a.field("controller", controller);
    a.field("barrier_certificate", certificate);
  }
};

}  // namespace formbench
