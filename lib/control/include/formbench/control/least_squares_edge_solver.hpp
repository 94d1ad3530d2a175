#pragma once
// Least-squares agent velocities from desired edge velocities (paper eq. (lyap_matrix_eq)):
//
//   find u (M x 2) with B1^T u ~= w (E x 2):  u = (B1^T)^+ w,
//
// the least-squares solution of minimum norm. When B1^T has full column rank (every agent has an
// edge to an entity) it is the unique minimiser (B1 B1^T)^{-1} B1 w; when B1^T is rank deficient,
// the minimum-norm choice adds nothing along null(B1^T) (e.g. no common drift of a graph with no
// entity edges). B1 is fixed for a controller, so (B1^T)^+ is factorised once.
#include <Eigen/Dense>

namespace formbench {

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

 private:
  Eigen::MatrixXd solution_operator_;  ///< pinv(B1): E x M
  int rank_ = 0;
};

}  // namespace formbench
