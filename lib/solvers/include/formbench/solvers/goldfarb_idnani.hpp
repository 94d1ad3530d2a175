#pragma once
// Goldfarb-Idnani dual active-set method for a strictly convex DenseQp (exact, finite).
//
//   minimize    1/2 x^T H x + f^T x      H symmetric positive definite (lower triangle read)
//   subject to  A_eq x = b_eq,  G x <= h
//
// D. Goldfarb and A. Idnani, "A numerically stable dual method for solving strictly convex
// quadratic programs", Math. Programming 27 (1983). Start at the unconstrained minimum
// x = -H^{-1} f, add the equality rows, then repeatedly pick the most violated inequality row
// and move primal and dual variables so that it becomes active, dropping active rows whose
// multiplier would turn negative. Every iterate is dual feasible, so when no row is violated the
// KKT conditions hold and x is the exact optimum (up to rounding). With H = L L^T the method keeps
// J = L^{-T} Q and R such that J^T N_active = [R; 0] (Q orthogonal, R upper triangular), updated
// by Givens rotations, so it never forms N^T H^{-1} N.
//
// The iteration itself is GoldfarbIdnaniCore (goldfarb_idnani_core.hpp); this solver adds the
// dense factorisation and the equality rows. The exact reference of the tests: the barrier
// certificate's own ProjectionQpSolver and Ipopt are checked against it.
#include <vector>

#include "formbench/solvers/dense_qp.hpp"
#include "formbench/solvers/goldfarb_idnani_core.hpp"

namespace formbench {

/// Solver object with its own workspace: repeated solves of same-sized problems do not allocate.
class GoldfarbIdnaniSolver : private GoldfarbIdnaniCore<GoldfarbIdnaniSolver> {
 public:
  explicit GoldfarbIdnaniSolver(GoldfarbIdnaniOptions options = {});

  /// Solve `qp`. Status: kOptimal (x is the minimiser), kInfeasible (no x satisfies the rows: the
  /// dual is unbounded), kIterationLimit, or kNumericalError (H not positive definite, non-finite
  /// data). x is the final iterate and only meaningful when optimal. Throws std::invalid_argument
  /// when the matrix sizes disagree.
  const QpResult& solve(const DenseQp& qp);

  const QpResult& result() const { return result_; }
  /// Lagrange multipliers of the last solve (>= 0 for inequalities, 0 on inactive rows), such that
  /// H x + f + A_eq^T nu + G^T lambda = 0 at the optimum.
  const Eigen::VectorXd& inequality_multipliers() const { return lambda_in_; }
  const Eigen::VectorXd& equality_multipliers() const { return lambda_eq_; }
  /// Indices of the inequality rows active at the optimum, in the order they were added.
  std::vector<int> active_inequalities() const;

 private:
  // Row k as n^T x >= b (Goldfarb and Idnani's convention): n = -G_k^T, b = -h_k for an
  // inequality; n = A_eq_k^T, b = b_eq_k for an equality (id -1-k).
  friend class GoldfarbIdnaniCore<GoldfarbIdnaniSolver>;
  double scan_scale();
  double residual(int k) const { return -slack_[k]; }
  double row_norm(int k) const { return row_norms_[k]; }
  double rhs(int k) const { return qp_->h[k]; }
  double slack(int k) const { return normal_.dot(result_.x) + qp_->h[k]; }
  void begin_row(int k) { normal_ = -qp_->G.row(k).transpose(); }
  RowDirectionNorms directions(int q);
  void primal_step(double t);
  void add_factor(double zn);
  void drop_factor(int position);

  const DenseQp* qp_ = nullptr;
  QpResult result_;
  int n_ = 0;
  Eigen::LLT<Eigen::MatrixXd> llt_;  ///< H = L L^T
  Eigen::MatrixXd J_;          ///< n x n, J J^T = H^{-1}
  Eigen::MatrixXd R_;          ///< n x n, leading active block upper triangular
  Eigen::VectorXd d_, z_, normal_;
  Eigen::VectorXd row_norms_, slack_;
  Eigen::VectorXd lambda_in_, lambda_eq_;
};

/// One-shot convenience: solve `qp` with a fresh GoldfarbIdnaniSolver.
QpResult solve_qp_goldfarb_idnani(const DenseQp& qp, const GoldfarbIdnaniOptions& options = {});

}  // namespace formbench
