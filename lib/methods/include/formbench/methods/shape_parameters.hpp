#pragma once
// The settings of the shape kinds (fs, af; configs/methods/fs.yaml, af.yaml): the box (or another
// shape for other team sizes), its controller (Lyapunov for fs, affine formation control for af) and the barrier certificate.
#include "formbench/control/affine_formation_controller.hpp"
#include "formbench/control/box_shape.hpp"
#include "formbench/control/formation_shape.hpp"
#include "formbench/control/lyapunov_formation_controller.hpp"
#include "formbench/control/undirected_graph.hpp"
#include "formbench/methods/certificate_settings.hpp"
#include "formbench/methods/method_parameters.hpp"

namespace formbench {

enum class AffineGraphKind { kComplete, kSpokesDiagonals, kWheel };
inline std::span<const EnumChoice<AffineGraphKind>> enum_choices(AffineGraphKind) {
  static constexpr EnumChoice<AffineGraphKind> kChoices[] = {{AffineGraphKind::kComplete, "complete"},
                                                             {AffineGraphKind::kSpokesDiagonals, "spokes_diagonals"},
                                                             {AffineGraphKind::kWheel, "wheel"}};
  return kChoices;
}
/// The 5-node graph (L, FL, FR, RR, RL) of an affine design on the box.
UndirectedGraph affine_graph(AffineGraphKind kind);
/// The graph of an affine design on `shape` for `agents` agents: affine_graph(kind) for the box,
/// the complete graph on agents + 1 nodes otherwise (the other kinds are box graphs; a shape of
/// another kind with them is refused when the config is read).
UndirectedGraph affine_graph(AffineGraphKind kind, const FormationShapeConfig& shape, int agents);

/// YAML section `affine`.
struct AffineSettings {
  AffineFormationConfig control;
  AffineGraphKind graph = AffineGraphKind::kComplete;
  void validate() const { check_fields(*this); }
  template <class Archive>
  void serialize(Archive& a) {
    a.inline_fields(control);
    a.field("graph", graph);
  }
};

struct ShapeParameters : MethodParameters {
  enum class Controller { kLyapunov, kAffine };
  Controller kind = Controller::kLyapunov;  ///< set by the kind (fs, af), not a key
  BoxShapeConfig box;
  FormationShapeConfig shape;           ///< YAML `shape` (default: the box)
  LyapunovControllerConfig controller;  ///< fs
  AffineSettings affine;                ///< af
  // On, the other fields at their defaults (a designated initialiser would have to list them all).
  CertificateSettings certificate = [] {
    CertificateSettings on;
    on.enabled = true;
    return on;
  }();

  /// The kind's sections of the method document: fs has `controller`, af `affine`. AF's checks
  /// of its design against the shape are made where the kind reads them (shape_method.cpp).
  template <class Archive>
  void serialize(Archive& a) {
    a.field("box", box);
    a.field("shape", shape);
    if (kind == Controller::kLyapunov)
      a.field("controller", controller);
    else
      a.field("affine", affine);
    a.field("barrier_certificate", certificate);
  }
};

}  // namespace formbench
