#include "formbench/solvers/goldfarb_idnani.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace formbench {
namespace {

void check_sizes(const DenseQp& qp) {
  const Eigen::Index n = qp.f.size();
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("DenseQp size mismatch: " + what);
  };
  if (qp.H.rows() != n || qp.H.cols() != n) fail("H must be n x n with n = size of f");
  if (qp.A_eq.rows() != qp.b_eq.size()) fail("A_eq must have as many rows as b_eq has entries");
  if (qp.A_eq.rows() > 0 && qp.A_eq.cols() != n) fail("A_eq must have n columns");
  if (qp.G.rows() != qp.h.size()) fail("G must have as many rows as h has entries");
  if (qp.G.rows() > 0 && qp.G.cols() != n) fail("G must have n columns");
}

bool all_finite(const DenseQp& qp) {
  return qp.H.allFinite() && qp.f.allFinite() && qp.A_eq.allFinite() && qp.b_eq.allFinite() &&
         qp.G.allFinite() && qp.h.allFinite();
}

}  // namespace

void GoldfarbIdnaniOptions::validate() const {
  if (max_iterations < 0)
    throw std::invalid_argument("QP options: max_iterations must be >= 0 (0 = automatic)");
  if (!(feasibility_tolerance > 0.0 && feasibility_tolerance < 1e-2))
    throw std::invalid_argument("QP options: feasibility_tolerance must be in (0, 1e-2)");
  if (!(dependence_tolerance > 0.0 && dependence_tolerance < 1e-2))
    throw std::invalid_argument("QP options: dependence_tolerance must be in (0, 1e-2)");
}

GoldfarbIdnaniSolver::GoldfarbIdnaniSolver(GoldfarbIdnaniOptions options) : GoldfarbIdnaniCore(options) {}

std::vector<int> GoldfarbIdnaniSolver::active_inequalities() const {
  std::vector<int> rows;
  for (int row : active_rows())
    if (row >= 0) rows.push_back(row);
  return rows;
}

double GoldfarbIdnaniSolver::scan_scale() {
  if (qp_->G.rows() > 0) slack_.noalias() = qp_->h - qp_->G * result_.x;
  return max_abs_entry(result_.x);
}

// Direction for the row in normal_: d = J^T n, dual step r = R^{-1} d1, |z|^2 = |d2|^2.
RowDirectionNorms GoldfarbIdnaniSolver::directions(int q) {
  d_.noalias() = J_.transpose() * normal_;
  r_.head(q) = d_.head(q);
  R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(r_.head(q));
  return {d_.tail(n_ - q).squaredNorm(), d_.squaredNorm()};
}

// Primal step z = J2 d2 (the columns of J beyond the active rows).
void GoldfarbIdnaniSolver::primal_step(double t) {
  const int q = static_cast<int>(active_.size());
  z_.noalias() = J_.rightCols(n_ - q) * d_.tail(n_ - q);
  result_.x += t * z_;
}

// Make the row whose J^T n is in d_ active: rotate columns q..n-1 of J so that d_ has zeros
// below position q; the leading part of d_ is then the new column of R.
void GoldfarbIdnaniSolver::add_factor(double) {
  const int q = static_cast<int>(active_.size());
  for (int j = n_ - 1; j > q; --j) {
    const double a = d_[j - 1];
    const double b = d_[j];
    if (b == 0.0) continue;
    const double h = std::hypot(a, b);
    const double c = a / h;
    const double s = b / h;
    d_[j - 1] = h;
    d_[j] = 0.0;
    for (int k = 0; k < n_; ++k) {
      const double left = J_(k, j - 1);
      const double right = J_(k, j);
      J_(k, j - 1) = c * left + s * right;
      J_(k, j) = -s * left + c * right;
    }
  }
  R_.col(q).head(q + 1) = d_.head(q + 1);
}

// Remove the active row at `position`: shift the later columns of R left, then restore the upper
// triangle with Givens rotations on rows of R (and the matching columns of J).
void GoldfarbIdnaniSolver::drop_factor(int position) {
  const int q = static_cast<int>(active_.size());
  for (int j = position; j < q - 1; ++j) R_.col(j).head(j + 2) = R_.col(j + 1).head(j + 2);
  R_.col(q - 1).setZero();
  const int new_q = q - 1;
  for (int j = position; j < new_q; ++j) {
    const double a = R_(j, j);
    const double b = R_(j + 1, j);
    if (b == 0.0) continue;
    const double h = std::hypot(a, b);
    const double c = a / h;
    const double s = b / h;
    for (int k = j; k < new_q; ++k) {
      const double top = R_(j, k);
      const double bottom = R_(j + 1, k);
      R_(j, k) = c * top + s * bottom;
      R_(j + 1, k) = -s * top + c * bottom;
    }
    R_(j + 1, j) = 0.0;
    for (int k = 0; k < n_; ++k) {
      const double left = J_(k, j);
      const double right = J_(k, j + 1);
      J_(k, j) = c * left + s * right;
      J_(k, j + 1) = -s * left + c * right;
    }
  }
}

const QpResult& GoldfarbIdnaniSolver::solve(const DenseQp& qp) {
  check_sizes(qp);
  const int n = qp.num_variables();
  const int m_eq = static_cast<int>(qp.A_eq.rows());
  const int m_in = static_cast<int>(qp.G.rows());
  qp_ = &qp;
  n_ = n;
  reset(m_in, n + 1, false);
  result_.status = QpStatus::kNotSet;
  result_.iterations = 0;
  result_.message.clear();
  result_.x.setZero(n);
  lambda_in_.setZero(m_in);
  lambda_eq_.setZero(m_eq);
  auto finish = [&](QpStatus status, std::string message) -> const QpResult& {
    result_.status = status;
    result_.message = std::move(message);
    result_.iterations = iterations_;
    result_.objective = qp.objective(result_.x);
    return result_;
  };
  if (!all_finite(qp)) return finish(QpStatus::kNumericalError, "non-finite entry in the QP data");

  llt_.compute(qp.H);
  if (llt_.info() != Eigen::Success)
    return finish(QpStatus::kNumericalError, "H is not positive definite");
  J_.setIdentity(n, n);
  llt_.matrixU().solveInPlace(J_);  // J = L^{-T}, so J J^T = H^{-1}
  Eigen::VectorXd& x = result_.x;
  x = llt_.solve(-qp.f);

  R_.setZero(n, n);
  d_.resize(n);
  z_.resize(n);
  normal_.resize(n);
  row_norms_.resize(m_in);
  slack_.resize(m_in);
  if (m_in > 0) row_norms_ = qp.G.rowwise().norm();
  const double tol = options().feasibility_tolerance;

  for (int k = 0; k < m_eq; ++k) {
    normal_ = qp.A_eq.row(k).transpose();
    const double residual = qp.b_eq[k] - normal_.dot(x);
    const int q = static_cast<int>(active_.size());
    const double zn = direction(q);
    ++iterations_;
    if (zn == 0.0) {
      // In the span of the equality rows already active: redundant if satisfied, else no x exists.
      if (std::abs(residual) <= tol * (1.0 + std::abs(qp.b_eq[k]) + normal_.norm() * max_abs_entry(x)))
        continue;
      return finish(QpStatus::kInfeasible,
                    "equality row " + std::to_string(k) + " contradicts the other equality rows");
    }
    const double t = residual / zn;
    primal_step(t);
    dual_step(t, q);
    add(-1 - k, t, zn);
  }
  fixed_ = static_cast<int>(active_.size());

  const QpStatus status = add_violated_rows(options().iteration_cap(n, m_eq + m_in));
  if (status == QpStatus::kIterationLimit) return finish(status, "iteration limit reached");
  if (status == QpStatus::kInfeasible)
    return finish(status, "inequality row " + std::to_string(infeasible_row()) +
                              " cannot be satisfied together with the active rows");
  for (std::size_t j = 0; j < active_.size(); ++j) {
    if (active_[j] >= 0) lambda_in_[active_[j]] = u_[j];
    else lambda_eq_[-1 - active_[j]] = -u_[j];
  }
  return finish(QpStatus::kOptimal, "");
}

QpResult solve_qp_goldfarb_idnani(const DenseQp& qp, const GoldfarbIdnaniOptions& options) {
  GoldfarbIdnaniSolver solver(options);
  return solver.solve(qp);
}

}  // namespace formbench
