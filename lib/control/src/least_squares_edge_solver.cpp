#include "formbench/control/least_squares_edge_solver.hpp"

#include <stdexcept>

namespace formbench {

LeastSquaresEdgeSolver::LeastSquaresEdgeSolver(const Eigen::MatrixXd& agent_incidence) {
  if (agent_incidence.rows() < 1 || agent_incidence.cols() < 1) {
    throw std::invalid_argument("least-squares edge solver: B1 must have at least one agent and one edge");
  }
  // Complete orthogonal decomposition: rank revealing, and its pseudo-inverse is the minimum-norm
  // least-squares operator also in the rank-deficient case.
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(agent_incidence.transpose());
  rank_ = static_cast<int>(cod.rank());
  solution_operator_ = cod.pseudoInverse().transpose();
}

void LeastSquaresEdgeSolver::solve(const Eigen::Matrix2Xd& edge_velocities,
                                   Eigen::Matrix2Xd& u_out) const {
  if (edge_velocities.cols() != solution_operator_.rows()) {
    throw std::invalid_argument("least-squares edge solver: expected one velocity per edge");
  }
  u_out.resize(2, solution_operator_.cols());
  u_out.noalias() = edge_velocities * solution_operator_;
}

}  // namespace formbench
