#pragma once
// Affine formation controller (AF; Zhao 2018, docs/design/affine_formation.md §5-§6), single
// integrators, one physical leader L (node 0) and informed leaders (default FL, FR):
//
//   informed leader i (§6.3):  u_i = v_L + Adot (r_i - r_L) - k_l (p_i - p_L - A (r_i - r_L)),
//                              A = I (world-fixed box) or R(psi_L) (box turns with the leader)
//   followers, law (20) with gain (§6.2):
//     gamma_i u_i = sum_j omega_ij v_j - k_p sum_j omega_ij (p_i - p_j),
//   stacked over the followers: Omega_ff u_f + Omega_fl v_l = -k_p (Omega_ff p_f + Omega_fl p_l),
//   solved exactly (the algebraic loop, option (a)) with G = -Omega_ff^{-1} Omega_fl:
//     u_f = G v_l - k_p (p_f - G p_l)         so   d/dt (p_f - G p_l) = -k_p (p_f - G p_l).
//   v_l = (v_L, the informed leaders' commanded and clipped velocities); every |u| is clipped.
// Omega comes from design_stress_matrix(r, graph) and must pass every check with the leader set
// {L} + informed leaders (Zhao A1-A3); otherwise the constructor throws std::invalid_argument.
#include <Eigen/Dense>
#include <string_view>
#include <vector>

#include "formbench/core/fields.hpp"
#include "formbench/control/speed_limit.hpp"
#include "formbench/control/undirected_graph.hpp"
#include "formbench/scene/scene.hpp"

namespace formbench {

/// The informed leaders' map A(t) from the nominal frame to the world.
enum class AffineLeaderFrame { kWorldFixed, kLeaderHeading };
inline std::span<const EnumChoice<AffineLeaderFrame>> enum_choices(AffineLeaderFrame) {
  static constexpr EnumChoice<AffineLeaderFrame> kChoices[] = {
      {AffineLeaderFrame::kWorldFixed, "world_fixed"}, {AffineLeaderFrame::kLeaderHeading, "leader_heading"}};
  return kChoices;
}

struct AffineFormationConfig {
  double follower_gain_per_s = 1.0;  ///< k_p of law (20): formation error ~ exp(-k_p t)
  double leader_gain_per_s = 1.0;    ///< k_l of the informed leaders' slot tracking
  double speed_limit_m_s = kRobotariumSpeedLimitMS;  ///< per-agent |u| clip
  AffineLeaderFrame leader_frame = AffineLeaderFrame::kWorldFixed;  ///< A = I or R(psi_L)
  /// Node indices (1..M; 0 is the physical leader) of the informed leaders: for the box FL, FR.
  /// Two adjacent corners: opposite ones are collinear with L and make Omega_ff singular.
  std::vector<int> informed_leaders = {1, 2};
  /// Throws FieldError naming the bad key (std::invalid_argument for informed_leaders).
  void validate() const;
  /// The YAML fields (informed_leaders is fixed by the box design, not configurable).
  template <class Archive>
  void serialize(Archive& a) {
    a.field("follower_gain_per_s", follower_gain_per_s, kPositive);
    a.field("leader_gain_per_s", leader_gain_per_s, kPositive);
    a.field("speed_limit_m_s", speed_limit_m_s, kPositive);
    a.field("leader_frame", leader_frame);
  }
};

class AffineFormationController {
 public:
  /// nominal: 2 x (M + 1) nominal configuration r, column 0 the leader, column k agent k - 1;
  /// graph: sensing graph on the M + 1 nodes (e.g. UndirectedGraph::complete(5)).
  AffineFormationController(const Eigen::Matrix2Xd& nominal, const UndirectedGraph& graph,
                            AffineFormationConfig config);

  /// agents: 2 x M positions [m]; leader position, velocity [m/s], heading psi_L [rad] and its
  /// rate [rad/s] (heading terms used only for kLeaderHeading). u_out: 2 x M velocities [m/s].
  /// Allocation-free once u_out is 2 x M.
  void compute(const Eigen::Matrix2Xd& agents, const Vec2& leader, const Vec2& leader_velocity,
               double leader_heading_rad, double leader_heading_rate_rad_s,
               Eigen::Matrix2Xd& u_out);

  /// max over followers of |p_f - G p_l|: distance to the affine image of the current leaders.
  double affine_error(const Eigen::Matrix2Xd& agents, const Vec2& leader) const;
  /// max over agents of |p_i - p_L - A (r_i - r_L)|: distance to the nominal slots carried by L.
  double slot_error(const Eigen::Matrix2Xd& agents, const Vec2& leader,
                    double leader_heading_rad) const;

  /// Omega (n x n, node order of the nominal configuration).
  const Eigen::MatrixXd& stress() const { return stress_; }
  /// G = -Omega_ff^{-1} Omega_fl: rows followers(), columns leaders().
  const Eigen::MatrixXd& follower_map() const { return follower_map_; }
  /// Leader nodes: 0 first, then the informed leaders.
  const std::vector<int>& leaders() const { return leaders_; }
  /// Follower nodes, ascending.
  const std::vector<int>& followers() const { return followers_; }
  int num_agents() const { return static_cast<int>(nominal_.cols()) - 1; }
  const AffineFormationConfig& config() const { return config_; }

 private:
  Eigen::Matrix2d frame(double heading_rad) const;
  void gather_positions(const Eigen::Matrix2Xd& agents, const Vec2& leader) const;

  Eigen::Matrix2Xd nominal_;
  AffineFormationConfig config_;
  Eigen::MatrixXd stress_;
  std::vector<int> leaders_;
  std::vector<int> followers_;
  Eigen::MatrixXd follower_map_;  ///< G
  Eigen::MatrixXd follower_map_t_;  ///< G^T, so 2 x n_l times it needs no transpose temporary
  // Work buffers (2 x n_l and 2 x n_f); mutable so the const error queries reuse them.
  mutable Eigen::Matrix2Xd leader_positions_;
  mutable Eigen::Matrix2Xd follower_positions_;
  mutable Eigen::Matrix2Xd follower_targets_;
  Eigen::Matrix2Xd leader_velocities_;
  Eigen::Matrix2Xd follower_velocities_;
};

}  // namespace formbench
