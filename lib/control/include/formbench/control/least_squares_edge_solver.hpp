#pragma once
// Least-squares agent velocities from desired edge velocities (paper eq. (lyap_matrix_eq)):
//
//   find u (M x 2) with B1^T u ~= w (E x 2):  u = (B1^T)^+ w,
//
// the least-squares solution of minimum norm. When B1^T has full column rank (every agent has an
// edge to an entity) it is the unique minimiser (B1 B1^T)^{-1} B1 w; when B1^T is rank deficient,
// the minimum-norm choice adds nothing along null(B1^T) (e.g. no common drift of a graph with no
// entity edges). B1 is fixed for a controller, so (B1^T)^+ is factorised once.
//
// For a large team the E x M product costs 2 E M flops (E = M (M + 1) / 2 with the complete
// graph: 127,500 for 50 agents). When B1 has full row rank and at most two nonzeros per edge
// (every formation graph), and the team has at least kFactoredSolveMinAgents agents, the solver
// instead forms s = B1 w edge by edge (2 flops an edge) and u = (B1 B1^T)^{-1} s with the inverse
// precomputed (2 M^2 flops). Both are the same exact solution; they agree to rounding (within
// 1e-12 relative, tests/control/lyapunov_controller_test.cpp). Teams below the threshold,
// the paper's 4 agents among them, keep the dense product and so their published results bit
// for bit.
#include <Eigen/Dense>
#include <vector>

namespace formbench {

/// The smallest team solved in factored form (see above).
inline constexpr int kFactoredSolveMinAgents = 5;

class LeastSquaresEdgeSolver {
 public:
  /// `agent_incidence` is B1 (M x E); it may be rank deficient.
  explicit LeastSquaresEdgeSolver(const Eigen::MatrixXd& agent_incidence);

  /// u_out (2 x M) = w (2 x E) * pinv(B1), i.e. column i of u_out is agent i's velocity.
  /// Allocation-free when u_out already has 2 x M.
  void solve(const Eigen::Matrix2Xd& edge_velocities, Eigen::Matrix2Xd& u_out) const;

  int num_agents() const { return static_cast<int>(solution_operator_.cols()); }
  int num_edges() const { return static_cast<int>(solution_operator_.rows()); }
  int rank() const { return rank_; }
  /// pinv(B1): E x M.
  const Eigen::MatrixXd& solution_operator() const { return solution_operator_; }
  /// Whether solve() uses the factored form.
  bool factored() const { return factored_; }
  /// The dense product w pinv(B1) whatever the team size (the reference the tests compare with).
  void solve_dense(const Eigen::Matrix2Xd& edge_velocities, Eigen::Matrix2Xd& u_out) const;

 private:
  struct EdgeEntries {
    int row_a = 0;
    double value_a = 0.0;
    int row_b = -1;  ///< -1: the edge has one agent entry
    double value_b = 0.0;
  };
  Eigen::MatrixXd solution_operator_;
  int rank_ = 0;
  bool factored_ = false;
  std::vector<EdgeEntries> entries_;   ///< factored: B1's nonzeros, edge by edge
  Eigen::MatrixXd gram_inverse_;       ///< factored: (B1 B1^T)^{-1}, M x M
  mutable Eigen::Matrix2Xd incidence_product_;  ///< factored: s = w B1^T, 2 x M
};

}  // namespace formbench
