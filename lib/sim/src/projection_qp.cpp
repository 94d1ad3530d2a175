#include "formbench/sim/projection_qp.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace formbench {

ProjectionQpSolver::ProjectionQpSolver(GoldfarbIdnaniOptions options) : GoldfarbIdnaniCore(options) {}

std::vector<double> ProjectionQpSolver::multipliers() const {
  std::vector<double> lambda(u_.size());
  for (std::size_t j = 0; j < u_.size(); ++j) lambda[j] = 2.0 * u_[j];
  return lambda;
}

double ProjectionQpSolver::gram(const ProjectionRow& a, const ProjectionRow& b) const {
  double s = 0.0;
  if (a.robot_a == b.robot_a) s += a.coef_a.dot(b.coef_a);
  if (b.robot_b >= 0 && a.robot_a == b.robot_b) s += a.coef_a.dot(b.coef_b);
  if (a.robot_b >= 0) {
    if (a.robot_b == b.robot_a) s += a.coef_b.dot(b.coef_a);
    if (b.robot_b >= 0 && a.robot_b == b.robot_b) s += a.coef_b.dot(b.coef_b);
  }
  return s;
}

// v = G_A g_p, w = L^{-1} v, r = L^{-T} w = M^{-1} G_A g_p; |z|^2 = |g_p|^2 - |w|^2.
RowDirectionNorms ProjectionQpSolver::directions(int q) {
  for (int j = 0; j < q; ++j) v_[j] = gram(row(active_[static_cast<std::size_t>(j)]), *current_);
  w_.head(q) = v_.head(q);
  L_.topLeftCorner(q, q).triangularView<Eigen::Lower>().solveInPlace(w_.head(q));
  r_.head(q) = w_.head(q);
  L_.topLeftCorner(q, q).transpose().triangularView<Eigen::Upper>().solveInPlace(r_.head(q));
  const double row_squared_norm = current_->squared_norm();
  return {row_squared_norm - w_.head(q).squaredNorm(), row_squared_norm};
}

// U += t z with z = -(g_p - sum_j r_j g_j): keeps the active rows tight.
void ProjectionQpSolver::primal_step(double t) {
  Eigen::Matrix2Xd& out = *out_;
  out.col(current_->robot_a) -= t * current_->coef_a;
  if (current_->robot_b >= 0) out.col(current_->robot_b) -= t * current_->coef_b;
  const int q = static_cast<int>(active_.size());
  for (int j = 0; j < q; ++j) {
    const ProjectionRow& a = row(active_[static_cast<std::size_t>(j)]);
    const double step = t * r_[j];
    out.col(a.robot_a) += step * a.coef_a;
    if (a.robot_b >= 0) out.col(a.robot_b) += step * a.coef_b;
  }
}

// The new last row of L: [w^T, sqrt(|z|^2)].
void ProjectionQpSolver::add_factor(double zn) {
  const int q = static_cast<int>(active_.size());
  L_.row(q).head(q) = w_.head(q).transpose();
  L_(q, q) = std::sqrt(zn);
}

// Remove active position `position`: delete its row and column of the Gram matrix, i.e. delete
// row `position` of L and rotate column pairs to make the rows below it triangular again.
void ProjectionQpSolver::drop_factor(int position) {
  const int q = static_cast<int>(active_.size());
  for (int i = position; i < q - 1; ++i)
    for (int c = 0; c <= i + 1; ++c) L_(i, c) = L_(i + 1, c);
  for (int j = position; j < q - 1; ++j) {
    const double a = L_(j, j);
    const double b = L_(j, j + 1);
    if (b == 0.0) continue;
    const double h = std::hypot(a, b);
    const double c = a / h;
    const double s = b / h;
    for (int i = j; i < q - 1; ++i) {
      const double left = L_(i, j);
      const double right = L_(i, j + 1);
      L_(i, j) = c * left + s * right;
      L_(i, j + 1) = -s * left + c * right;
    }
    L_(j, j + 1) = 0.0;
  }
}

QpStatus ProjectionQpSolver::solve(const std::vector<ProjectionRow>& rows,
                                   const Eigen::Matrix2Xd& nominal, Eigen::Matrix2Xd& out,
                                   const std::vector<int>* hint) {
  const int n_robots = static_cast<int>(nominal.cols());
  const int m = static_cast<int>(rows.size());
  for (int k = 0; k < m; ++k) {
    const ProjectionRow& row = rows[static_cast<std::size_t>(k)];
    if (row.robot_a < 0 || row.robot_a >= n_robots || row.robot_b >= n_robots ||
        row.robot_b < -1 || row.robot_b == row.robot_a)
      throw std::invalid_argument("ProjectionQpSolver: row " + std::to_string(k) +
                                  " names robots outside [0, N) or the same robot twice");
  }
  if (hint != nullptr)
    for (int k : *hint)
      if (k < 0 || k >= m)
        throw std::invalid_argument("ProjectionQpSolver: hint row " + std::to_string(k) + " out of range");
  out = nominal;
  rows_ = &rows;
  out_ = &out;
  // Storage for the largest possible active set and candidate list, so a step that needs more
  // rows than any step before does not allocate: after the first call at a size, none does.
  const int capacity = std::min(2 * n_robots, m) + 1;
  reset(m, capacity, true);
  row_norm_.resize(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k)
    row_norm_[static_cast<std::size_t>(k)] = std::sqrt(rows[static_cast<std::size_t>(k)].squared_norm());
  if (L_.rows() < capacity) {
    L_.setZero(capacity, capacity);
    v_.resize(capacity);
    w_.resize(capacity);
  }
  if (hint != nullptr) candidates_.assign(hint->begin(), hint->end());
  return add_violated_rows(options().iteration_cap(2 * n_robots, m));
}

DenseQp ProjectionQpSolver::to_dense(const std::vector<ProjectionRow>& rows,
                                     const Eigen::Matrix2Xd& nominal) {
  const Eigen::Index n = 2 * nominal.cols();
  DenseQp qp;
  qp.H = 2.0 * Eigen::MatrixXd::Identity(n, n);
  qp.f = -2.0 * Eigen::Map<const Eigen::VectorXd>(nominal.data(), n);
  qp.A_eq.resize(0, n);
  qp.b_eq.resize(0);
  qp.G = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows.size()), n);
  qp.h.resize(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const ProjectionRow& row = rows[k];
    const Eigen::Index r = static_cast<Eigen::Index>(k);
    qp.G.block<1, 2>(r, 2 * row.robot_a) = row.coef_a.transpose();
    if (row.robot_b >= 0) qp.G.block<1, 2>(r, 2 * row.robot_b) = row.coef_b.transpose();
    qp.h[r] = row.rhs;
  }
  return qp;
}

}  // namespace formbench
