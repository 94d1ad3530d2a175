#include "formbench/control/least_squares_edge_solver.hpp"

#include <stdexcept>
#include <utility>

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

  const auto m = agent_incidence.rows();
  if (m < kFactoredSolveMinAgents || rank_ != m) return;
  std::vector<EdgeEntries> entries;
  for (Eigen::Index e = 0; e < agent_incidence.cols(); ++e) {
    EdgeEntries edge;
    int nonzeros = 0;
    for (Eigen::Index i = 0; i < m; ++i) {
      const double v = agent_incidence(i, e);
      if (v == 0.0) continue;
      if (nonzeros == 0) edge = {static_cast<int>(i), v, -1, 0.0};
      if (nonzeros == 1) edge.row_b = static_cast<int>(i), edge.value_b = v;
      ++nonzeros;
    }
    if (nonzeros > 2) return;  // not a formation graph: keep the dense product
    entries.push_back(edge);
  }
  const Eigen::MatrixXd gram = agent_incidence * agent_incidence.transpose();
  gram_inverse_ = gram.llt().solve(Eigen::MatrixXd::Identity(m, m));
  entries_ = std::move(entries);
  incidence_product_.resize(2, m);
  factored_ = true;
}

void LeastSquaresEdgeSolver::solve(const Eigen::Matrix2Xd& edge_velocities,
                                   Eigen::Matrix2Xd& u_out) const {
  if (edge_velocities.cols() != solution_operator_.rows()) {
    throw std::invalid_argument("least-squares edge solver: expected one velocity per edge");
  }
  if (!factored_) {
    solve_dense(edge_velocities, u_out);
    return;
  }
  u_out.resize(2, solution_operator_.cols());
  incidence_product_.setZero();
  for (std::size_t e = 0; e < entries_.size(); ++e) {
    const EdgeEntries& edge = entries_[e];
    const auto w = edge_velocities.col(static_cast<Eigen::Index>(e));
    incidence_product_.col(edge.row_a) += edge.value_a * w;
    if (edge.row_b >= 0) incidence_product_.col(edge.row_b) += edge.value_b * w;
  }
  u_out.noalias() = incidence_product_ * gram_inverse_;
}

void LeastSquaresEdgeSolver::solve_dense(const Eigen::Matrix2Xd& edge_velocities, Eigen::Matrix2Xd& u_out) const {
  if (edge_velocities.cols() != solution_operator_.rows()) {
    throw std::invalid_argument("least-squares edge solver: expected one velocity per edge");
  }
  u_out.resize(2, solution_operator_.cols());
  u_out.noalias() = edge_velocities * solution_operator_;
}

}  // namespace formbench
