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
// Used for the barrier-certificate reference QP and the small simplex-constrained weight fits of
// the adaptive-weights planner (paper eq. (adaptive_weights)); the project's exact QP solver.
#include <vector>

#include "formbench/solvers/dense_qp.hpp"

namespace formbench {

struct GoldfarbIdnaniOptions {
  /// Iteration cap (each add or drop of a row is one iteration); 0 means 100 + 10 (n + m_eq + m_in).
  int max_iterations = 0;
  /// A row counts as violated when G_k x - h_k > tol (1 + |h_k| + |G_k| |x|) (same for |A x - b|).
  double feasibility_tolerance = 1e-10;
  /// A new row is linearly dependent on the active ones when its component outside their span
  /// (in the H^{-1} metric) is below this fraction of its full norm.
  double dependence_tolerance = 1e-12;
  void validate() const;
};

/// Solver object with its own workspace: repeated solves of same-sized problems do not allocate.
class GoldfarbIdnaniSolver {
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
  void add_active(int row_id);
  void drop_active(int position);

  GoldfarbIdnaniOptions options_;
  QpResult result_;
  int n_ = 0;
  int active_count_ = 0;
  Eigen::LLT<Eigen::MatrixXd> llt_;  ///< H = L L^T
  Eigen::MatrixXd J_;          ///< n x n, J J^T = H^{-1}
  Eigen::MatrixXd R_;          ///< n x n, leading active_count_ block upper triangular
  Eigen::VectorXd d_, z_, r_, u_, normal_;
  std::vector<int> active_;    ///< row id per active position: -1-k for equality k, k for inequality k
  std::vector<char> is_active_;
  Eigen::VectorXd row_norms_, slack_;
  Eigen::VectorXd lambda_in_, lambda_eq_;
};

/// One-shot convenience: solve `qp` with a fresh GoldfarbIdnaniSolver.
QpResult solve_qp_goldfarb_idnani(const DenseQp& qp, const GoldfarbIdnaniOptions& options = {});

}  // namespace formbench
