#include "shape_method.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "builtin_method_kinds.hpp"
#include "formbench/core/fields.hpp"
#include "formbench/core/printf_text.hpp"
#include "formbench/scene/formation_layout.hpp"

namespace formbench {

UndirectedGraph affine_graph(AffineGraphKind kind) {
  switch (kind) {
    case AffineGraphKind::kComplete: return UndirectedGraph::complete(5);
    case AffineGraphKind::kWheel: return UndirectedGraph::box_wheel();
    case AffineGraphKind::kSpokesDiagonals: {
      UndirectedGraph g(5);  // L=0, FL=1, FR=2, RR=3, RL=4
      for (int i = 1; i <= 4; ++i) g.add_edge(0, i);
      g.add_edge(1, 3);
      g.add_edge(2, 4);
      return g;
    }
  }
  return UndirectedGraph::complete(5);
}

UndirectedGraph affine_graph(AffineGraphKind kind, const FormationShapeConfig& shape, int agents) {
  if (shape.kind == ShapeKind::kBox) return affine_graph(kind);
  if (kind != AffineGraphKind::kComplete)
    throw std::invalid_argument("the affine graph '" + std::string(to_string(kind)) +
                                "' is a graph of the box; shape '" + to_string(shape.kind) + "' takes graph complete");
  return UndirectedGraph::complete(agents + 1);
}

namespace {
/// AF with A = R(psi_L) needs the leader's heading tracked even when the box config says
/// world-fixed: the heading filter of BoxShape is what supplies psi_L.
BoxShapeConfig heading_box(const ShapeParameters& p) {
  BoxShapeConfig c = p.box;
  if (p.kind == ShapeParameters::Controller::kAffine &&
      p.affine.control.leader_frame == AffineLeaderFrame::kLeaderHeading)
    c.orientation = BoxOrientation::kLeaderHeading;
  return c;
}

struct ShapeSummary final : MethodSummary {
  double mean_slot_error_m = 0.0;
  /// Mean over steps of the largest agent-leader distance (robot centres): how far the farthest
  /// agent strays, the measure of the paper's "agents so far away" (docs/calibration.md).
  double mean_max_leader_distance_m = 0.0;
  std::optional<CertificateSummary> certificate;
  nlohmann::json to_json() const override {
    nlohmann::json j;
    j["mean_slot_error_m"] = mean_slot_error_m;
    j["mean_max_leader_distance_m"] = mean_max_leader_distance_m;
    if (certificate) j["certificate"] = certificate->to_json();
    return j;
  }
  std::string brief() const override {
    return printf_text("mean slot error %.3f m", mean_slot_error_m);
  }
};

/// AF's design check: an invalid stress design is a config error now, not a silent bad controller
/// later. The box fixes the team (4 agents) and is checked here; a ring or grid depends on the
/// team size and is checked (section 4.3 of docs/design/affine_formation.md) for each environment
/// when an experiment is loaded, and again when a trial builds the method.
void check_affine_design(YamlReader& r, const ShapeParameters& p) {
  const YamlReader a = r.child("affine", true);
  if (p.shape.kind == ShapeKind::kBox) {
    try {
      AffineFormationController probe(box_nominal_configuration(p.box), affine_graph(p.affine.graph),
                                      p.affine.control);
    } catch (const std::invalid_argument& e) {
      a.fail("graph", std::string("invalid affine formation design: ") + e.what());
    }
  } else if (p.affine.graph != AffineGraphKind::kComplete) {
    a.fail("graph", std::string("graph '") + to_string(p.affine.graph) + "' is a graph of the box; shape '" +
                        to_string(p.shape.kind) + "' takes graph complete");
  }
}

/// fs and af: the shape kinds' fields (ShapeParameters::serialize), then af's design check.
template <ShapeParameters::Controller kKind>
std::shared_ptr<MethodParameters> parse_shape(YamlReader& r) {
  ShapeParameters initial;
  initial.kind = kKind;
  std::shared_ptr<ShapeParameters> p = read_method_parameters(r, std::move(initial));
  if constexpr (kKind == ShapeParameters::Controller::kAffine) check_affine_design(r, *p);
  return p;
}

std::unique_ptr<FormationMethod> make_shape(const MethodParameters& parameters, const MethodContext& c) {
  return std::make_unique<ShapeMethod>(dynamic_cast<const ShapeParameters&>(parameters), c.scene,
                                       c.settings.robotarium);
}
}  // namespace

namespace {
/// The bench's cases of a shape kind: the box for 4 agents, the grid for larger teams.
MethodBench shape_bench(const std::string& label, const std::string& config, double large_team_target) {
  MethodBench bench;
  bench.cases = {{label, config, {}}};
  bench.scaling = {{label, config, {}, {{"shape.kind", "grid"}}, large_team_target}};
  bench.certificate = [](const MethodParameters& p) -> const CertificateSettings* {
    return &dynamic_cast<const ShapeParameters&>(p).certificate;
  };
  return bench;
}
}  // namespace

MethodKind fs_method_kind() {
  MethodKind kind{"fs", "fixed box shape, Lyapunov controller + barrier certificate", false,
                  &parse_shape<ShapeParameters::Controller::kLyapunov>, &make_shape,
                  &write_method_parameters<ShapeParameters>, shape_bench("FS", "fs.yaml", 3000.0)};  // large team: issue 15, docs/performance.md
  kind.bench.cases.front().times_certificate = true;
  kind.bench.cases.front().step_target_steps_per_s = 110000.0;  // docs/performance.md
  return kind;
}

MethodKind af_method_kind() {
  return {"af", "affine formation control of the box + barrier certificate", false,
          &parse_shape<ShapeParameters::Controller::kAffine>, &make_shape, &write_method_parameters<ShapeParameters>,
          shape_bench("AF", "af.yaml", 0.0)};
}

namespace {
/// The shape's slot offsets for the scene's team, refusing a team the shape or AF cannot hold.
Eigen::Matrix2Xd team_offsets(const ShapeParameters& params, const Scene& scene) {
  const int m = scene.num_agents();
  if (params.kind == ShapeParameters::Controller::kAffine && m < 2)
    throw std::invalid_argument(
        "affine formation control needs at least 2 agents: the leader and its agents must span the plane "
        "affinely (Zhao's assumption A1, docs/design/affine_formation.md section 3); the scene has " +
        std::to_string(m));
  Eigen::Matrix2Xd offsets = shape_offsets(params.shape, params.box, m);
  const double separation = min_layout_separation_m(offsets);
  const CertificateSettings& c = params.certificate;
  if (params.shape.kind != ShapeKind::kBox && c.enabled && separation < c.certificate.safety_radius_m) {
    throw std::invalid_argument(
        printf_text("the %s of %d agents puts slots %.3g m apart, closer than the barrier certificate's "
                    "safety radius %.3g m (use a larger ring_radius_m, or the grid)",
                    to_string(params.shape.kind), m, separation, c.certificate.safety_radius_m));
  }
  return offsets;
}
}  // namespace

ShapeMethod::ShapeMethod(const ShapeParameters& params, const Scene& scene, const RobotariumConstants& constants)
    : params_(params),
      scene_(scene),
      dt_s_(constants.dt_s),
      box_(heading_box(params), team_offsets(params, scene), 0.0),
      certificate_(params.certificate, params.faults, scene) {
  const int m = scene.num_agents();
  if (params.kind == ShapeParameters::Controller::kLyapunov) {
    lyapunov_.emplace(m, params.controller);
  } else {
    affine_.emplace(shape_nominal_configuration(params.shape, params.box, m),
                    affine_graph(params.affine.graph, params.shape, m), params.affine.control);
  }
  look_agents_.resize(2, m);
  slots_.resize(2, m);
  u_.resize(2, m);
}

void ShapeMethod::step(const MethodStepInput& in, Eigen::Matrix2Xd& si) {
  const int m = scene_.num_agents();
  if (in.step == params_.faults.throw_at_step)
    throw std::runtime_error("fault injection: exception thrown at step " + std::to_string(in.step));
  look_agents_ = in.lookahead->block(0, 1, 2, m);
  const Vec2 leader = in.lookahead->col(0);
  {
    PhaseTimer timer(in.profile, &StepProfile::controller_s);
    box_.update_heading(in.leader_velocity, dt_s_);
    box_.slots_into(leader, slots_);
    if (lyapunov_) {
      lyapunov_->compute(look_agents_, slots_, leader, leader, in.leader_velocity, u_);
    } else {
      const double heading = box_.heading_rad();
      double rate = 0.0;
      if (steps_ > 0) rate = std::remainder(heading - previous_heading_, 2.0 * M_PI) / dt_s_;
      previous_heading_ = heading;
      affine_->compute(look_agents_, leader, in.leader_velocity, heading, rate, u_);
    }
    formation_error_sum_ += (look_agents_ - slots_).colwise().norm().mean();
    double farthest = 0.0;
    for (int i = 1; i <= m; ++i)
      farthest = std::max(farthest, (in.poses->col(i).head<2>() - in.poses->col(0).head<2>()).norm());
    farthest_sum_ += farthest;
  }
  ++steps_;
  si.block(0, 1, 2, m) = u_;
  PhaseTimer timer(in.profile, &StepProfile::certificate_s);
  certificate_.apply(in.step, *in.lookahead, si);
}

std::unique_ptr<MethodSummary> ShapeMethod::summary() const {
  auto s = std::make_unique<ShapeSummary>();
  s->mean_slot_error_m = steps_ ? formation_error_sum_ / steps_ : 0.0;
  s->mean_max_leader_distance_m = steps_ ? farthest_sum_ / steps_ : 0.0;
  s->certificate = certificate_.summary();
  return s;
}

}  // namespace formbench
