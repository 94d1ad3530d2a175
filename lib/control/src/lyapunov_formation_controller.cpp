#include "formbench/control/lyapunov_formation_controller.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace formbench {

namespace {

std::vector<FormationEdge> edges_for(int num_agents, int num_extra_entities,
                                     const LyapunovControllerConfig& config) {
  config.validate();
  if (num_extra_entities < 0) {
    throw std::invalid_argument("lyapunov controller: num_extra_entities must be >= 0");
  }
  return build_formation_edges(num_agents, 1 + num_extra_entities,
                               {config.agent_agent_edges, config.agent_entity_edges});
}

}  // namespace

struct LyapunovFormationController::Inputs {
  const Eigen::Matrix2Xd& agents;
  const Eigen::Matrix2Xd& desired_agents;
  const Vec2& leader;
  const Vec2& desired_leader;
  const Vec2& leader_velocity;
  const Eigen::Matrix2Xd& entities;
  const Eigen::Matrix2Xd& desired_entities;
  const Eigen::Matrix2Xd& entity_velocities;
};

LyapunovFormationController::LyapunovFormationController(int num_agents,
                                                         LyapunovControllerConfig config,
                                                         int num_extra_entities)
    : num_agents_(num_agents),
      num_extra_entities_(num_extra_entities),
      config_(config),
      edges_(edges_for(num_agents, num_extra_entities, config)),
      solver_(agent_incidence(edges_, num_agents)),
      edge_velocities_(2, static_cast<Eigen::Index>(edges_.size())),
      no_entities_(2, 0) {}

void LyapunovFormationController::check_inputs(const Inputs& in) const {
  if (in.agents.cols() != num_agents_ || in.desired_agents.cols() != num_agents_) {
    throw std::invalid_argument("lyapunov controller: expected " + std::to_string(num_agents_) +
                                " agent and desired-agent columns");
  }
  const bool has_entity_edges = config_.agent_entity_edges && num_extra_entities_ > 0;
  if (has_entity_edges && in.entities.cols() == 0) {
    throw std::invalid_argument(
        "lyapunov controller: built with agent-entity edges to " +
        std::to_string(num_extra_entities_) + " entities; call compute() with the entities");
  }
  if (in.entities.cols() != 0 &&
      (in.entities.cols() != num_extra_entities_ || in.desired_entities.cols() != num_extra_entities_ ||
       in.entity_velocities.cols() != num_extra_entities_)) {
    throw std::invalid_argument("lyapunov controller: expected " +
                                std::to_string(num_extra_entities_) +
                                " columns of entities, desired entities and entity velocities");
  }
}

Vec2 LyapunovFormationController::edge_error(const Inputs& in, const FormationEdge& edge) const {
  const int i = edge.tail_agent;
  const int j = edge.head_node;
  if (j < num_agents_) {
    return (in.agents.col(i) - in.agents.col(j)) - (in.desired_agents.col(i) - in.desired_agents.col(j));
  }
  const int m = j - num_agents_;
  if (m == 0) return (in.agents.col(i) - in.leader) - (in.desired_agents.col(i) - in.desired_leader);
  return (in.agents.col(i) - in.entities.col(m - 1)) -
         (in.desired_agents.col(i) - in.desired_entities.col(m - 1));
}

void LyapunovFormationController::compute_impl(const Inputs& in, Eigen::Matrix2Xd& u_out) {
  check_inputs(in);
  const double k = config_.gain_per_s;
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    const FormationEdge& edge = edges_[e];
    Vec2 w = -k * edge_error(in, edge);
    // Entity edges: the row of -B2^T ds/dt is +ds_j/dt (B2 has -1 at the head entity).
    if (edge.head_node == num_agents_) {
      w += in.leader_velocity;
    } else if (edge.head_node > num_agents_) {
      w += in.entity_velocities.col(edge.head_node - num_agents_ - 1);
    }
    edge_velocities_.col(static_cast<Eigen::Index>(e)) = w;
  }
  solver_.solve(edge_velocities_, u_out);
  clip_speeds(u_out, config_.speed_limit_m_s);
}

double LyapunovFormationController::lyapunov_impl(const Inputs& in) const {
  check_inputs(in);
  double v = 0.0;
  for (const FormationEdge& edge : edges_) v += 0.5 * edge_error(in, edge).squaredNorm();
  return v;
}

void LyapunovFormationController::compute(const Eigen::Matrix2Xd& agents,
                                          const Eigen::Matrix2Xd& desired_agents,
                                          const Vec2& leader, const Vec2& desired_leader,
                                          const Vec2& leader_velocity, Eigen::Matrix2Xd& u_out) {
  compute_impl({agents, desired_agents, leader, desired_leader, leader_velocity, no_entities_,
                no_entities_, no_entities_},
               u_out);
}

void LyapunovFormationController::compute(
    const Eigen::Matrix2Xd& agents, const Eigen::Matrix2Xd& desired_agents, const Vec2& leader,
    const Vec2& desired_leader, const Vec2& leader_velocity, const Eigen::Matrix2Xd& entities,
    const Eigen::Matrix2Xd& desired_entities, const Eigen::Matrix2Xd& entity_velocities,
    Eigen::Matrix2Xd& u_out) {
  compute_impl({agents, desired_agents, leader, desired_leader, leader_velocity, entities,
                desired_entities, entity_velocities},
               u_out);
}

double LyapunovFormationController::lyapunov_value(const Eigen::Matrix2Xd& agents,
                                                   const Eigen::Matrix2Xd& desired_agents,
                                                   const Vec2& leader,
                                                   const Vec2& desired_leader) const {
  const Vec2 zero = Vec2::Zero();
  return lyapunov_impl({agents, desired_agents, leader, desired_leader, zero, no_entities_,
                        no_entities_, no_entities_});
}

double LyapunovFormationController::lyapunov_value(const Eigen::Matrix2Xd& agents,
                                                   const Eigen::Matrix2Xd& desired_agents,
                                                   const Vec2& leader, const Vec2& desired_leader,
                                                   const Eigen::Matrix2Xd& entities,
                                                   const Eigen::Matrix2Xd& desired_entities) const {
  const Vec2 zero = Vec2::Zero();
  return lyapunov_impl({agents, desired_agents, leader, desired_leader, zero, entities,
                        desired_entities, entities});
}

}  // namespace formbench
