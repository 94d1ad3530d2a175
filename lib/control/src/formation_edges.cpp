#include "formbench/control/formation_edges.hpp"

#include <stdexcept>
#include <string>

namespace formbench {

std::vector<FormationEdge> build_formation_edges(int num_agents, int num_entities,
                                                 const FormationGraphOptions& options) {
  if (num_agents < 1) {
    throw std::invalid_argument("formation graph: num_agents must be >= 1, got " +
                                std::to_string(num_agents));
  }
  if (num_entities < 1) {
    throw std::invalid_argument("formation graph: num_entities must count the leader (>= 1), got " +
                                std::to_string(num_entities));
  }
  std::vector<FormationEdge> edges;
  for (int i = 0; i < num_agents; ++i) edges.push_back({i, num_agents});
  if (options.agent_agent_edges) {
    for (int i = 0; i < num_agents; ++i) {
      for (int j = i + 1; j < num_agents; ++j) edges.push_back({i, j});
    }
  }
  if (options.agent_entity_edges) {
    for (int i = 0; i < num_agents; ++i) {
      for (int m = 1; m < num_entities; ++m) edges.push_back({i, num_agents + m});
    }
  }
  return edges;
}

Eigen::MatrixXd agent_incidence(const std::vector<FormationEdge>& edges, int num_agents) {
  Eigen::MatrixXd b1 = Eigen::MatrixXd::Zero(num_agents, static_cast<Eigen::Index>(edges.size()));
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const auto col = static_cast<Eigen::Index>(k);
    b1(edges[k].tail_agent, col) = 1.0;
    if (edges[k].head_node < num_agents) b1(edges[k].head_node, col) = -1.0;
  }
  return b1;
}

Eigen::MatrixXd entity_incidence(const std::vector<FormationEdge>& edges, int num_agents,
                                 int num_entities) {
  Eigen::MatrixXd b2 = Eigen::MatrixXd::Zero(num_entities, static_cast<Eigen::Index>(edges.size()));
  for (std::size_t k = 0; k < edges.size(); ++k) {
    if (edges[k].head_node >= num_agents) {
      b2(edges[k].head_node - num_agents, static_cast<Eigen::Index>(k)) = -1.0;
    }
  }
  return b2;
}

}  // namespace formbench
