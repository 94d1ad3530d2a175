#pragma once
// MethodParameters: the typed settings of a formation system (configs/methods/*.yaml, schema in
// docs/methods.md). Which sections a kind uses:
//   fp-aw: planner, adaptive_weights, controller       fp: planner, static_weights, controller
//   fs:    box, controller, barrier_certificate         af: box, affine, barrier_certificate
#include <optional>
#include <vector>

#include "formbench/control/affine_formation_controller.hpp"
#include "formbench/control/box_shape.hpp"
#include "formbench/control/undirected_graph.hpp"
#include "formbench/control/lyapunov_formation_controller.hpp"
#include "formbench/costs/basis_function.hpp"
#include "formbench/planner/adaptive_weights.hpp"
#include "formbench/planner/formation_planner.hpp"
#include "formbench/sim/barrier_certificate.hpp"

namespace formbench {

enum class AffineGraphKind { kComplete, kSpokesDiagonals, kWheel };
/// The 5-node graph (L, FL, FR, RR, RL) of an affine design.
UndirectedGraph affine_graph(AffineGraphKind kind);

/// Test-only switches that make a run fail on purpose (docs/reliability.md); all off by default.
struct FaultInjection {
  int nan_basis_at_step = -1;        ///< a basis value becomes NaN at this step
  int throw_at_step = -1;            ///< the method throws at this step
  int infeasible_certificate_at_step = -1;  ///< the certificate gets contradictory rows
  bool any() const {
    return nan_basis_at_step >= 0 || throw_at_step >= 0 || infeasible_certificate_at_step >= 0;
  }
};

struct MethodParameters {
  // Planning methods (fp-aw, fp).
  std::vector<BasisSpec> basis;
  FormationPlannerConfig planner;
  int replan_every_steps = 1;
  AdaptiveWeightsConfig adaptive;              ///< fp-aw
  std::optional<std::vector<double>> initial_weights;  ///< fp-aw: default uniform 1/N
  std::optional<std::vector<double>> static_weights;   ///< fp: default a uniform draw on the simplex
  // Shape methods (fs, af) and every controller.
  LyapunovControllerConfig controller;
  BoxShapeConfig box;
  AffineFormationConfig affine;
  AffineGraphKind affine_graph = AffineGraphKind::kComplete;
  bool certificate_enabled = false;
  bool certificate_obstacle_rows = true;
  bool certificate_fail_on_infeasible = false;  ///< fail the run instead of applying on_infeasible
  BarrierCertificateConfig certificate;
  FaultInjection faults;
};

}  // namespace formbench
