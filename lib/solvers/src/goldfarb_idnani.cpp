#include "formbench/solvers/goldfarb_idnani.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace formbench {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Internally every row is written as n^T x >= b (Goldfarb and Idnani's convention): an equality
// row k gives n = A_eq_k^T, b = b_eq_k; an inequality row G_k x <= h_k gives n = -G_k^T, b = -h_k.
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
    throw std::invalid_argument("GoldfarbIdnaniOptions.max_iterations must be >= 0 (0 = automatic)");
  if (!(feasibility_tolerance > 0.0 && feasibility_tolerance < 1e-2))
    throw std::invalid_argument("GoldfarbIdnaniOptions.feasibility_tolerance must be in (0, 1e-2)");
  if (!(dependence_tolerance > 0.0 && dependence_tolerance < 1e-2))
    throw std::invalid_argument("GoldfarbIdnaniOptions.dependence_tolerance must be in (0, 1e-2)");
}

GoldfarbIdnaniSolver::GoldfarbIdnaniSolver(GoldfarbIdnaniOptions options) : options_(options) {
  options_.validate();
}

std::vector<int> GoldfarbIdnaniSolver::active_inequalities() const {
  std::vector<int> rows;
  for (int j = 0; j < active_count_; ++j)
    if (active_[j] >= 0) rows.push_back(active_[j]);
  return rows;
}

// Make the row whose J^T n is in d_ active: rotate columns active_count_..n-1 of J so that d_ has
// zeros below position active_count_; the leading part of d_ is then the new column of R.
void GoldfarbIdnaniSolver::add_active(int row_id) {
  const int q = active_count_;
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
  active_[q] = row_id;
  if (row_id >= 0) is_active_[row_id] = 1;
  ++active_count_;
}

// Remove the active row at `position`: shift the later columns of R left, then restore the upper
// triangle with Givens rotations on rows of R (and the matching columns of J).
void GoldfarbIdnaniSolver::drop_active(int position) {
  const int q = active_count_;
  if (active_[position] >= 0) is_active_[active_[position]] = 0;
  for (int j = position; j < q - 1; ++j) {
    R_.col(j).head(j + 2) = R_.col(j + 1).head(j + 2);
    active_[j] = active_[j + 1];
    u_[j] = u_[j + 1];
  }
  R_.col(q - 1).setZero();
  u_[q - 1] = 0.0;
  --active_count_;
  const int new_q = active_count_;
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
  n_ = n;
  result_.status = QpStatus::kNotSet;
  result_.iterations = 0;
  result_.message.clear();
  result_.x.setZero(n);
  lambda_in_.setZero(m_in);
  lambda_eq_.setZero(m_eq);
  auto finish = [&](QpStatus status, std::string message) -> const QpResult& {
    result_.status = status;
    result_.message = std::move(message);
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
  r_.resize(n);
  u_.setZero(n);
  normal_.resize(n);
  active_.assign(static_cast<std::size_t>(n), 0);
  is_active_.assign(static_cast<std::size_t>(m_in), 0);
  active_count_ = 0;
  row_norms_.resize(m_in);
  slack_.resize(m_in);
  if (m_in > 0) row_norms_ = qp.G.rowwise().norm();
  const int max_iterations =
      options_.max_iterations > 0 ? options_.max_iterations : 100 + 10 * (n + m_eq + m_in);
  const double tol = options_.feasibility_tolerance;
  const double dep = options_.dependence_tolerance;

  // Direction for the row in normal_: d = J^T n, primal step z = J2 d2, dual step r = R^{-1} d1.
  // Returns |d2|^2 = z^T n, or 0 when the row depends linearly on the active rows.
  auto directions = [&]() {
    const int q = active_count_;
    d_.noalias() = J_.transpose() * normal_;
    r_.head(q) = d_.head(q);
    R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(r_.head(q));
    const double d2_squared = d_.tail(n - q).squaredNorm();
    if (q == n || !(d2_squared > dep * dep * d_.squaredNorm())) return 0.0;
    z_.noalias() = J_.rightCols(n - q) * d_.tail(n - q);
    return d2_squared;
  };

  for (int k = 0; k < m_eq; ++k) {
    normal_ = qp.A_eq.row(k).transpose();
    const double residual = qp.b_eq[k] - normal_.dot(x);
    const double zn = directions();
    ++result_.iterations;
    if (zn == 0.0) {
      // In the span of the equality rows already active: redundant if satisfied, else no x exists.
      if (std::abs(residual) <= tol * (1.0 + std::abs(qp.b_eq[k]) + normal_.norm() * x.norm()))
        continue;
      return finish(QpStatus::kInfeasible,
                    "equality row " + std::to_string(k) + " contradicts the other equality rows");
    }
    const double t = residual / zn;
    const int q = active_count_;
    x += t * z_;
    u_.head(q) -= t * r_.head(q);
    u_[q] = t;
    add_active(-1 - k);
  }
  const int equalities_active = active_count_;

  Eigen::VectorXd& slack = slack_;  // h - G x
  for (;;) {
    if (result_.iterations >= max_iterations)
      return finish(QpStatus::kIterationLimit, "iteration limit reached");
    // Step 1: the most violated inequality row (violation per unit row norm).
    if (m_in > 0) slack.noalias() = qp.h - qp.G * x;
    const double x_norm = x.norm();
    int p = -1;
    double worst = 0.0;
    for (int k = 0; k < m_in; ++k) {
      if (is_active_[k]) continue;
      const double violation = -slack[k];
      if (!(violation > tol * (1.0 + std::abs(qp.h[k]) + row_norms_[k] * x_norm))) continue;
      const double score = violation / std::max(row_norms_[k], 1e-300);
      if (score > worst) {
        worst = score;
        p = k;
      }
    }
    if (p < 0) break;

    // Step 2: make row p active, dropping active rows whose multiplier reaches zero on the way.
    normal_ = -qp.G.row(p).transpose();
    double s_p = slack[p];  // n^T x - b for this row, negative while violated
    double u_new = 0.0;
    for (;;) {
      if (++result_.iterations > max_iterations)
        return finish(QpStatus::kIterationLimit, "iteration limit reached");
      const int q = active_count_;
      const double zn = directions();
      double t1 = kInfinity;  // longest dual step keeping active multipliers >= 0
      int drop = -1;
      for (int j = equalities_active; j < q; ++j) {
        if (r_[j] > 0.0 && u_[j] / r_[j] < t1) {
          t1 = u_[j] / r_[j];
          drop = j;
        }
      }
      const double t2 = zn > 0.0 ? -s_p / zn : kInfinity;  // step that satisfies row p
      const double t = std::min(t1, t2);
      if (t == kInfinity)
        return finish(QpStatus::kInfeasible,
                      "inequality row " + std::to_string(p) + " cannot be satisfied together with the active rows");
      u_.head(q) -= t * r_.head(q);
      u_new += t;
      if (zn == 0.0) {  // dual step only
        drop_active(drop);
        continue;
      }
      x += t * z_;
      if (t2 <= t1) {
        u_[q] = u_new;
        add_active(p);
        break;
      }
      drop_active(drop);
      s_p = normal_.dot(x) + qp.h[p];
    }
  }

  for (int j = 0; j < active_count_; ++j) {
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
