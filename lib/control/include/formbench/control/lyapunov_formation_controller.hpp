#pragma once
// Lyapunov formation controller (paper section "Formation Control", eqs. (displacements),
// (errors), (lyapunov_function), (diff_lyap), (input_conditions), (input_conditions_2),
// (lyap_matrix_eq)), derived afresh (docs/notes/control.md):
//
//   agents x_i with dx_i/dt = u_i; entities s_j with known velocities (entity 0 = the leader).
//   edge k = (agent i -> node j):  d_k = x_i - z_j (actual),  dhat_k = xhat_i - zhat_j (desired,
//   from the planned / shape positions, held constant between plans)
//   e_k = d_k - dhat_k      (eq. (errors); the paper prints e^s with d^x, it is d^s - dhat^s)
//   V = 1/2 sum_k |e_k|^2   (eq. (lyapunov_function))
//   de/dt = B1^T u + B2^T ds/dt; asking de/dt = -k e edge by edge gives
//   B1^T u = -k e - B2^T ds/dt      (eq. (lyap_matrix_eq) with the desired/actual slips fixed)
//   u = (B1^T)^+ (-k e - B2^T ds/dt), then every edge row: entity edge w_k = -k e_k + ds_j/dt,
//   agent edge w_k = -k e_k.
//   Result: P e decays as exp(-k t) (P = projector onto range(B1^T)) and dV/dt = -k |P e|^2 <= 0
//   when (I - P) B2^T ds/dt = 0, which holds with the leader as the only moving entity.
//   Finally every |u_i| is clipped to the speed limit (with desired displacements taken from
//   positions, as here, |v_leader| < limit keeps every error non-increasing under the clip).
#include <Eigen/Dense>
#include <vector>

#include "formbench/core/fields.hpp"
#include "formbench/control/formation_edges.hpp"
#include "formbench/control/least_squares_edge_solver.hpp"
#include "formbench/control/speed_limit.hpp"
#include "formbench/scene/scene.hpp"

namespace formbench {

struct LyapunovControllerConfig {
  /// k [1/s]: each edge error decays as exp(-k t). 1/s = the Robotarium SI position controller's
  /// gain and the AF gains, so methods differ in their references, not in their stiffness.
  double gain_per_s = 1.0;
  /// Per-agent clip of |u| [m/s]; the Robotarium's 0.2 m/s maximum linear speed.
  double speed_limit_m_s = kRobotariumSpeedLimitMS;
  bool agent_agent_edges = true;    ///< complete agent-agent graph; false: none
  bool agent_entity_edges = false;  ///< edges from every agent to every extra entity
  /// Throws FieldError naming the bad key.
  void validate() const { check_fields(*this); }
  /// The YAML fields (agent_entity_edges is set by code, not by configs).
  template <class Archive>
  void serialize(Archive& a) {
    a.field("gain_per_s", gain_per_s, kPositive);
    a.field("speed_limit_m_s", speed_limit_m_s, kPositive);
    a.field("agent_agent_edges", agent_agent_edges);
  }
};

class LyapunovFormationController {
 public:
  /// `num_extra_entities`: uncontrollable entities besides the leader that the compute overload
  /// with entities passes (they get edges only when config.agent_entity_edges).
  LyapunovFormationController(int num_agents, LyapunovControllerConfig config,
                              int num_extra_entities = 0);

  /// agents, desired_agents: 2 x M current (look-ahead) and desired positions [m];
  /// leader, desired_leader: the leader's current and desired position (the desired displacement
  /// to the leader is desired_agent_i - desired_leader); leader_velocity [m/s].
  /// u_out: 2 x M agent velocities [m/s]. Allocation-free once u_out is 2 x M.
  void compute(const Eigen::Matrix2Xd& agents, const Eigen::Matrix2Xd& desired_agents,
               const Vec2& leader, const Vec2& desired_leader, const Vec2& leader_velocity,
               Eigen::Matrix2Xd& u_out);
  /// The same with the extra entities (2 x K-1 each: positions, desired positions, velocities).
  void compute(const Eigen::Matrix2Xd& agents, const Eigen::Matrix2Xd& desired_agents,
               const Vec2& leader, const Vec2& desired_leader, const Vec2& leader_velocity,
               const Eigen::Matrix2Xd& entities, const Eigen::Matrix2Xd& desired_entities,
               const Eigen::Matrix2Xd& entity_velocities, Eigen::Matrix2Xd& u_out);

  /// V = 1/2 sum over edges of |e_k|^2 (eq. (lyapunov_function)).
  double lyapunov_value(const Eigen::Matrix2Xd& agents, const Eigen::Matrix2Xd& desired_agents,
                        const Vec2& leader, const Vec2& desired_leader) const;
  double lyapunov_value(const Eigen::Matrix2Xd& agents, const Eigen::Matrix2Xd& desired_agents,
                        const Vec2& leader, const Vec2& desired_leader,
                        const Eigen::Matrix2Xd& entities,
                        const Eigen::Matrix2Xd& desired_entities) const;

  int num_agents() const { return num_agents_; }
  int num_extra_entities() const { return num_extra_entities_; }
  const LyapunovControllerConfig& config() const { return config_; }
  const std::vector<FormationEdge>& edges() const { return edges_; }
  const LeastSquaresEdgeSolver& solver() const { return solver_; }

 private:
  struct Inputs;
  void check_inputs(const Inputs& in) const;
  Vec2 edge_error(const Inputs& in, const FormationEdge& edge) const;
  void compute_impl(const Inputs& in, Eigen::Matrix2Xd& u_out);
  double lyapunov_impl(const Inputs& in) const;

  int num_agents_;
  int num_extra_entities_;
  LyapunovControllerConfig config_;
  std::vector<FormationEdge> edges_;
  LeastSquaresEdgeSolver solver_;
  Eigen::Matrix2Xd edge_velocities_;  ///< 2 x E work buffer
  Eigen::Matrix2Xd no_entities_;      ///< 2 x 0, for the leader-only overloads
};

}  // namespace formbench
