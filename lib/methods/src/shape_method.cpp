#include "shape_method.hpp"

#include <cmath>
#include <stdexcept>

namespace formbench {

namespace {
/// AF with A = R(psi_L) needs the leader's heading tracked even when the box config says
/// world-fixed: the heading filter of BoxShape is what supplies psi_L.
BoxShapeConfig heading_box(ShapeMethod::Kind kind, const MethodParameters& p) {
  BoxShapeConfig c = p.box;
  if (kind == ShapeMethod::Kind::kAffine && p.affine.leader_frame == AffineLeaderFrame::kLeaderHeading)
    c.orientation = BoxOrientation::kLeaderHeading;
  return c;
}
}  // namespace

ShapeMethod::ShapeMethod(Kind kind, const MethodParameters& params, const Scene& scene,
                         const RobotariumConstants& constants)
    : kind_(kind),
      params_(params),
      scene_(scene),
      dt_s_(constants.dt_s),
      box_(heading_box(kind, params), 0.0) {
  const int m = scene.num_agents();
  if (kind == Kind::kFixedShape) {
    if (m != kBoxCorners)
      throw std::invalid_argument("the box shape needs exactly 4 agents, the scene has " + std::to_string(m));
    lyapunov_.emplace(m, params.controller);
  } else {
    if (m != kBoxCorners)
      throw std::invalid_argument("the affine box design needs exactly 4 agents, the scene has " +
                                  std::to_string(m));
    affine_.emplace(box_nominal_configuration(params.box), affine_graph(params.affine_graph), params.affine);
  }
  if (params.certificate_enabled) certificate_.emplace(params.certificate, scene.arena);
  if (params.certificate_obstacle_rows) obstacles_ = scene.obstacles;
  look_agents_.resize(2, m);
  slots_.resize(2, m);
  u_.resize(2, m);
  certified_.resize(2, scene.num_robots());
  trace_.desired.resize(2, m);
}

void ShapeMethod::step(const MethodStepInput& in, Eigen::Matrix2Xd& si) {
  const int m = scene_.num_agents();
  if (in.step == params_.faults.throw_at_step)
    throw std::runtime_error("fault injection: exception thrown at step " + std::to_string(in.step));
  look_agents_ = in.lookahead->block(0, 1, 2, m);
  const Vec2 leader = in.lookahead->col(0);
  box_.update_heading(in.leader_velocity, dt_s_);
  slots_ = box_.slots(leader);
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
  ++steps_;
  trace_.desired = slots_;
  si.block(0, 1, 2, m) = u_;
  if (certificate_) {
    if (in.step == params_.faults.infeasible_certificate_at_step) {
      // Two robots on the same spot: the pair row is 0 <= gamma h^3 < 0, which nothing satisfies.
      Eigen::Matrix2Xd broken = *in.lookahead;
      broken.col(1) = broken.col(0);
      certificate_->apply(broken, si, obstacles_, certified_);
    } else {
      certificate_->apply(*in.lookahead, si, obstacles_, certified_);
    }
    if (certificate_->last_status() != CertificateStatus::kOptimal && params_.certificate_fail_on_infeasible)
      throw std::runtime_error(std::string("barrier certificate QP ") +
                               to_string(certificate_->last_status()) + " at step " +
                               std::to_string(in.step));
    si = certified_;
  }
}

nlohmann::json ShapeMethod::summary() const {
  nlohmann::json j;
  j["mean_slot_error_m"] = steps_ ? formation_error_sum_ / steps_ : 0.0;
  if (certificate_)
    j["certificate"] = {{"calls", certificate_->calls()}, {"infeasible", certificate_->infeasible_count()},
                        {"iteration_limit", certificate_->iteration_limit_count()}};
  return j;
}

}  // namespace formbench
