#pragma once
// The directed edge set of the Lyapunov formation controller and its incidence matrices.
//
//   nodes: agents 0..M-1 (controllable), then entities M..M+K-1 (uncontrollable; entity 0 = the
//   leader). Every edge k starts at an agent i (its tail) and ends at a node j (its head); its
//   displacement is d_k = z_i - z_j. Node-by-edge incidence B = [B1; B2] (paper: B = [B1 B2] as
//   B^T = [B1^T B2^T]): B(i, k) = +1, B(j, k) = -1, so d = B^T z per coordinate.
//   B1 (M x E) holds the agent rows, B2 (K x E) the entity rows.
#include <Eigen/Dense>
#include <vector>

namespace formbench {

struct FormationEdge {
  int tail_agent = 0;  ///< agent index 0..M-1
  int head_node = 0;   ///< < M: an agent; >= M: entity head_node - M (entity 0 = leader)
};

struct FormationGraphOptions {
  bool agent_agent_edges = true;    ///< the complete agent-agent graph (false: none)
  bool agent_entity_edges = false;  ///< an edge from every agent to every extra entity (1..K-1)
};

/// Edges in a fixed order: agent-leader (i -> leader, i = 0..M-1; always present), then
/// agent-agent (i -> j for i < j), then agent-entity (i -> entity m, m = 1..K-1).
/// num_entities counts the leader (>= 1). Throws std::invalid_argument on bad counts.
std::vector<FormationEdge> build_formation_edges(int num_agents, int num_entities,
                                                 const FormationGraphOptions& options);

/// B1: M x E, the agent rows of the incidence matrix.
Eigen::MatrixXd agent_incidence(const std::vector<FormationEdge>& edges, int num_agents);
/// B2: K x E, the entity rows of the incidence matrix.
Eigen::MatrixXd entity_incidence(const std::vector<FormationEdge>& edges, int num_agents,
                                 int num_entities);

}  // namespace formbench
