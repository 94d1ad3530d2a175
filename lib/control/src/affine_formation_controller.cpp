#include "formbench/control/affine_formation_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "formbench/control/stress_check.hpp"
#include "formbench/control/stress_matrix.hpp"

namespace formbench {

void AffineFormationConfig::validate() const {
  check_fields(*this);
  if (informed_leaders.empty()) {
    throw std::invalid_argument("affine formation: informed_leaders must not be empty");
  }
  for (int node : informed_leaders) {
    if (node < 1) {
      throw std::invalid_argument(
          "affine formation: informed_leaders are agent nodes >= 1 (node 0 is the physical "
          "leader), got " + std::to_string(node));
    }
  }
}

namespace {

Eigen::Matrix2Xd validated_nominal(const Eigen::Matrix2Xd& nominal, const UndirectedGraph& graph,
                                   const AffineFormationConfig& config) {
  config.validate();
  if (graph.num_nodes() != nominal.cols()) {
    throw std::invalid_argument("affine formation: the graph has " + std::to_string(graph.num_nodes()) +
                                " nodes but the nominal configuration " +
                                std::to_string(nominal.cols()));
  }
  for (int node : config.informed_leaders) {
    if (node >= nominal.cols()) {
      throw std::invalid_argument("affine formation: informed leader node " + std::to_string(node) +
                                  " outside the nominal configuration");
    }
  }
  return nominal;
}

std::vector<int> leader_nodes(const AffineFormationConfig& config) {
  std::vector<int> leaders{0};
  leaders.insert(leaders.end(), config.informed_leaders.begin(), config.informed_leaders.end());
  return leaders;
}

}  // namespace

AffineFormationController::AffineFormationController(const Eigen::Matrix2Xd& nominal,
                                                     const UndirectedGraph& graph,
                                                     AffineFormationConfig config)
    : nominal_(validated_nominal(nominal, graph, config)),
      config_(std::move(config)),
      stress_(design_stress_matrix(nominal_, graph)),
      leaders_(leader_nodes(config_)),
      followers_(follower_nodes(static_cast<int>(nominal_.cols()), leaders_)) {
  require_valid_stress_matrix(stress_, nominal_, graph, leaders_);
  follower_map_ = follower_target_map(stress_, leaders_);
  follower_map_t_ = follower_map_.transpose();
  const auto nl = static_cast<Eigen::Index>(leaders_.size());
  const auto nf = static_cast<Eigen::Index>(followers_.size());
  leader_positions_.resize(2, nl);
  leader_velocities_.resize(2, nl);
  follower_positions_.resize(2, nf);
  follower_targets_.resize(2, nf);
  follower_velocities_.resize(2, nf);
}

Eigen::Matrix2d AffineFormationController::frame(double heading_rad) const {
  if (config_.leader_frame == AffineLeaderFrame::kWorldFixed) return Eigen::Matrix2d::Identity();
  return Eigen::Rotation2Dd(heading_rad).toRotationMatrix();
}

void AffineFormationController::gather_positions(const Eigen::Matrix2Xd& agents,
                                                 const Vec2& leader) const {
  if (agents.cols() != num_agents()) {
    throw std::invalid_argument("affine formation: expected " + std::to_string(num_agents()) +
                                " agent columns, got " + std::to_string(agents.cols()));
  }
  const auto position = [&](int node) -> Vec2 { return node == 0 ? leader : Vec2(agents.col(node - 1)); };
  for (std::size_t l = 0; l < leaders_.size(); ++l) {
    leader_positions_.col(static_cast<Eigen::Index>(l)) = position(leaders_[l]);
  }
  for (std::size_t f = 0; f < followers_.size(); ++f) {
    follower_positions_.col(static_cast<Eigen::Index>(f)) = position(followers_[f]);
  }
}

void AffineFormationController::compute(const Eigen::Matrix2Xd& agents, const Vec2& leader,
                                        const Vec2& leader_velocity, double leader_heading_rad,
                                        double leader_heading_rate_rad_s, Eigen::Matrix2Xd& u_out) {
  gather_positions(agents, leader);
  u_out.resize(2, num_agents());
  const Eigen::Matrix2d a = frame(leader_heading_rad);
  // Adot = psi_dot R(psi) J with J the +90 degree rotation; zero for the world-fixed frame.
  Eigen::Matrix2d a_dot = Eigen::Matrix2d::Zero();
  if (config_.leader_frame == AffineLeaderFrame::kLeaderHeading) {
    Eigen::Matrix2d j;
    j << 0.0, -1.0, 1.0, 0.0;
    a_dot = leader_heading_rate_rad_s * a * j;
  }
  const Vec2 r_leader = nominal_.col(0);
  leader_velocities_.col(0) = leader_velocity;
  for (std::size_t l = 1; l < leaders_.size(); ++l) {
    const int node = leaders_[l];
    const Vec2 offset = nominal_.col(node) - r_leader;
    const Vec2 slot_error = leader_positions_.col(static_cast<Eigen::Index>(l)) - leader - a * offset;
    Vec2 u = leader_velocity + a_dot * offset - config_.leader_gain_per_s * slot_error;
    const double speed = u.norm();
    if (speed > config_.speed_limit_m_s) u *= config_.speed_limit_m_s / speed;
    leader_velocities_.col(static_cast<Eigen::Index>(l)) = u;
    u_out.col(node - 1) = u;
  }
  // Law (20) stacked over the followers, solved exactly: u_f = G v_l - k_p (p_f - G p_l).
  follower_targets_.noalias() = leader_positions_ * follower_map_t_;
  follower_velocities_.noalias() = leader_velocities_ * follower_map_t_;
  follower_velocities_ -= config_.follower_gain_per_s * (follower_positions_ - follower_targets_);
  clip_speeds(follower_velocities_, config_.speed_limit_m_s);
  for (std::size_t f = 0; f < followers_.size(); ++f) {
    u_out.col(followers_[f] - 1) = follower_velocities_.col(static_cast<Eigen::Index>(f));
  }
}

double AffineFormationController::affine_error(const Eigen::Matrix2Xd& agents,
                                               const Vec2& leader) const {
  gather_positions(agents, leader);
  follower_targets_.noalias() = leader_positions_ * follower_map_t_;
  return followers_.empty() ? 0.0 : (follower_positions_ - follower_targets_).colwise().norm().maxCoeff();
}

double AffineFormationController::slot_error(const Eigen::Matrix2Xd& agents, const Vec2& leader,
                                             double leader_heading_rad) const {
  if (agents.cols() != num_agents()) {
    throw std::invalid_argument("affine formation: expected " + std::to_string(num_agents()) +
                                " agent columns");
  }
  const Eigen::Matrix2d a = frame(leader_heading_rad);
  double worst = 0.0;
  for (int i = 0; i < num_agents(); ++i) {
    const Vec2 slot = leader + a * (nominal_.col(i + 1) - nominal_.col(0));
    worst = std::max(worst, (Vec2(agents.col(i)) - slot).norm());
  }
  return worst;
}

}  // namespace formbench
