#pragma once
// ProjectionQpSolver: the Goldfarb-Idnani dual active-set method (GoldfarbIdnaniCore,
// formbench/solvers/goldfarb_idnani_core.hpp) specialised to the barrier-certificate QP
//
//   minimize  ||U - U_hat||^2   over U = [u_1, ..., u_N] (2 x N)
//   subject to  g_k . U <= b_k,  where each row g_k touches at most two robots
//
// With H = 2I the method's factor J J^T = H^{-1} is trivial, so instead of a dense QR it keeps
// the Cholesky factor L of the active rows' Gram matrix M = G_A G_A^T (q x q, q active rows):
//   for a violated row p:  r = M^{-1} G_A g_p,  primal step z = -(g_p - G_A^T r),
//   |z|^2 = |g_p|^2 - |L^{-1} G_A g_p|^2, full step t = -(b_p - g_p.U) / |z|^2,
//   partial step t1 = min over r_j > 0 of lambda_j / r_j (drop row j).
// Rows are never stored densely: a Gram entry or a product touches at most four 2-vectors, so an
// iteration costs O(q^2 + number of rows) and nothing depends on N x rows.
// Which violated row to add is free in Goldfarb-Idnani; this solver looks first at candidate rows
// (a hint such as the previous step's active set, then the rows found violated by the last full
// scan) and scans all rows only when no candidate is violated. Every solve ends with a full scan
// that finds no violated row, so the answer is the exact optimum whatever the hint.
#include <Eigen/Dense>
#include <vector>

#include "formbench/solvers/dense_qp.hpp"
#include "formbench/solvers/goldfarb_idnani_core.hpp"

namespace formbench {

/// One row g . U <= rhs with g = coef_a in robot_a's columns and coef_b in robot_b's.
struct ProjectionRow {
  int robot_a = 0;
  Eigen::Vector2d coef_a = Eigen::Vector2d::Zero();
  int robot_b = -1;  ///< -1 when the row touches robot_a only; never equal to robot_a
  Eigen::Vector2d coef_b = Eigen::Vector2d::Zero();
  double rhs = 0.0;

  double dot(const Eigen::Matrix2Xd& U) const {
    double s = coef_a.dot(U.col(robot_a));
    if (robot_b >= 0) s += coef_b.dot(U.col(robot_b));
    return s;
  }
  double squared_norm() const { return coef_a.squaredNorm() + (robot_b >= 0 ? coef_b.squaredNorm() : 0.0); }
};

class ProjectionQpSolver : private GoldfarbIdnaniCore<ProjectionQpSolver> {
 public:
  /// max_iterations 0 means 100 + 10 (2N + rows).
  explicit ProjectionQpSolver(GoldfarbIdnaniOptions options = {});

  /// Project `nominal` onto the rows. `out` receives the optimum (resized to 2 x N); when the
  /// status is not optimal it holds the last iterate, which callers must not use as a result.
  /// `hint`: row indices tried first when choosing the row to add. Throws std::invalid_argument
  /// for a row naming a robot outside [0, N) or with robot_b == robot_a.
  QpStatus solve(const std::vector<ProjectionRow>& rows, const Eigen::Matrix2Xd& nominal,
                 Eigen::Matrix2Xd& out, const std::vector<int>* hint = nullptr);

  /// Rows active at the last optimum and their multipliers lambda >= 0 for the objective
  /// ||U - U_hat||^2, so that 2 (U - U_hat) + sum_k lambda_k g_k = 0.
  using GoldfarbIdnaniCore::active_rows;
  std::vector<double> multipliers() const;
  using GoldfarbIdnaniCore::iterations;

  /// The same problem as a DenseQp (H = 2I, f = -2 U_hat, G dense), for reference solvers.
  static DenseQp to_dense(const std::vector<ProjectionRow>& rows, const Eigen::Matrix2Xd& nominal);

 private:
  friend class GoldfarbIdnaniCore<ProjectionQpSolver>;
  double scan_scale() const { return max_abs_entry(*out_); }
  double residual(int k) const { return row(k).dot(*out_) - row(k).rhs; }
  double row_norm(int k) const { return row_norm_[static_cast<std::size_t>(k)]; }
  double rhs(int k) const { return row(k).rhs; }
  double slack(int k) const { return row(k).rhs - row(k).dot(*out_); }
  void begin_row(int k) { current_ = &row(k); }
  RowDirectionNorms directions(int q);
  void primal_step(double t);
  void add_factor(double zn);
  void drop_factor(int position);

  const ProjectionRow& row(int k) const { return (*rows_)[static_cast<std::size_t>(k)]; }
  double gram(const ProjectionRow& a, const ProjectionRow& b) const;

  const std::vector<ProjectionRow>* rows_ = nullptr;
  Eigen::Matrix2Xd* out_ = nullptr;
  const ProjectionRow* current_ = nullptr;  ///< the row being added
  std::vector<double> row_norm_;
  Eigen::MatrixXd L_;             ///< lower-triangular Cholesky factor of the active Gram matrix
  Eigen::VectorXd v_, w_;
};

}  // namespace formbench
