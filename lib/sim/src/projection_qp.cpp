#include "formbench/sim/projection_qp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace formbench {
namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

void ProjectionQpOptions::validate() const {
  if (max_iterations < 0)
    throw std::invalid_argument("ProjectionQpOptions.max_iterations must be >= 0 (0 = automatic)");
  if (!(feasibility_tolerance > 0.0 && feasibility_tolerance < 1e-2))
    throw std::invalid_argument("ProjectionQpOptions.feasibility_tolerance must be in (0, 1e-2)");
  if (!(dependence_tolerance > 0.0 && dependence_tolerance < 1e-2))
    throw std::invalid_argument("ProjectionQpOptions.dependence_tolerance must be in (0, 1e-2)");
}

ProjectionQpSolver::ProjectionQpSolver(ProjectionQpOptions options) : options_(options) {
  options_.validate();
}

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

// Remove active position `position`: delete its row and column of the Gram matrix, i.e. delete
// row `position` of L and rotate column pairs to make the rows below it triangular again.
void ProjectionQpSolver::drop(int position) {
  const int q = static_cast<int>(active_.size());
  is_active_[static_cast<std::size_t>(active_[static_cast<std::size_t>(position)])] = 0;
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
  active_.erase(active_.begin() + position);
  u_.erase(u_.begin() + position);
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
  out = nominal;
  iterations_ = 0;
  // Storage for the largest possible active set and candidate list, so a step that needs more
  // rows than any step before does not allocate: after the first call at a size, none does.
  const int capacity = std::min(2 * n_robots, m) + 1;
  active_.clear();
  u_.clear();
  active_.reserve(static_cast<std::size_t>(capacity));
  u_.reserve(static_cast<std::size_t>(capacity));
  candidates_.reserve(static_cast<std::size_t>(m));
  is_active_.assign(static_cast<std::size_t>(m), 0);
  row_norm_.resize(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k)
    row_norm_[static_cast<std::size_t>(k)] = std::sqrt(rows[static_cast<std::size_t>(k)].squared_norm());
  if (L_.rows() < capacity) {
    L_.setZero(capacity, capacity);
    v_.resize(capacity);
    w_.resize(capacity);
    r_.resize(capacity);
  }
  if (hint != nullptr)
    for (int k : *hint)
      if (k < 0 || k >= m)
        throw std::invalid_argument("ProjectionQpSolver: hint row " + std::to_string(k) + " out of range");
  const int max_iterations =
      options_.max_iterations > 0 ? options_.max_iterations : 100 + 10 * (2 * n_robots + m);
  const double tol = options_.feasibility_tolerance;
  const double dep = options_.dependence_tolerance;

  // Most violated row (violation per unit row norm) among the candidates or, with
  // `scan_all`, among all rows; a full scan also makes every violated row a candidate, so most
  // later choices look at a few rows instead of all of them.
  candidates_.clear();
  if (hint != nullptr) candidates_.assign(hint->begin(), hint->end());
  auto most_violated = [&](bool scan_all) {
    const double u_max = n_robots > 0 ? out.cwiseAbs().maxCoeff() : 0.0;
    int best = -1;
    double worst = 0.0;
    auto violated = [&](int k) {
      if (is_active_[static_cast<std::size_t>(k)]) return false;
      const ProjectionRow& row = rows[static_cast<std::size_t>(k)];
      const double norm = row_norm_[static_cast<std::size_t>(k)];
      const double violation = row.dot(out) - row.rhs;
      if (!(violation > tol * (1.0 + std::abs(row.rhs) + norm * u_max))) return false;
      const double score = violation / std::max(norm, 1e-300);
      if (score > worst) {
        worst = score;
        best = k;
      }
      return true;
    };
    if (scan_all) {
      candidates_.clear();
      for (int k = 0; k < m; ++k)
        if (violated(k)) candidates_.push_back(k);
    } else {
      for (int k : candidates_) violated(k);
    }
    return best;
  };

  for (;;) {
    if (iterations_ >= max_iterations) return QpStatus::kIterationLimit;
    int p = most_violated(false);
    if (p < 0) p = most_violated(true);
    if (p < 0) return QpStatus::kOptimal;

    const ProjectionRow& row = rows[static_cast<std::size_t>(p)];
    const double row_squared_norm = row.squared_norm();
    double slack = row.rhs - row.dot(out);  // negative while violated
    double u_new = 0.0;
    for (;;) {
      if (++iterations_ > max_iterations) return QpStatus::kIterationLimit;
      const int q = static_cast<int>(active_.size());
      for (int j = 0; j < q; ++j) v_[j] = gram(rows[static_cast<std::size_t>(active_[static_cast<std::size_t>(j)])], row);
      w_.head(q) = v_.head(q);
      L_.topLeftCorner(q, q).triangularView<Eigen::Lower>().solveInPlace(w_.head(q));
      r_.head(q) = w_.head(q);
      L_.topLeftCorner(q, q).transpose().triangularView<Eigen::Upper>().solveInPlace(r_.head(q));
      double zn = row_squared_norm - w_.head(q).squaredNorm();
      if (!(zn > dep * row_squared_norm)) zn = 0.0;

      double t1 = kInfinity;
      int drop_position = -1;
      for (int j = 0; j < q; ++j) {
        if (r_[j] > 0.0 && u_[static_cast<std::size_t>(j)] / r_[j] < t1) {
          t1 = u_[static_cast<std::size_t>(j)] / r_[j];
          drop_position = j;
        }
      }
      const double t2 = zn > 0.0 ? -slack / zn : kInfinity;
      const double t = std::min(t1, t2);
      if (t == kInfinity) return QpStatus::kInfeasible;
      for (int j = 0; j < q; ++j) u_[static_cast<std::size_t>(j)] -= t * r_[j];
      u_new += t;
      if (zn == 0.0) {  // row p lies in the span of the active rows: dual step only
        drop(drop_position);
        continue;
      }
      // Primal step U += t z with z = -(g_p - sum_j r_j g_j): keeps active rows tight.
      out.col(row.robot_a) -= t * row.coef_a;
      if (row.robot_b >= 0) out.col(row.robot_b) -= t * row.coef_b;
      for (int j = 0; j < q; ++j) {
        const ProjectionRow& a = rows[static_cast<std::size_t>(active_[static_cast<std::size_t>(j)])];
        const double step = t * r_[j];
        out.col(a.robot_a) += step * a.coef_a;
        if (a.robot_b >= 0) out.col(a.robot_b) += step * a.coef_b;
      }
      if (t2 <= t1) {
        L_.row(q).head(q) = w_.head(q).transpose();
        L_(q, q) = std::sqrt(zn);
        active_.push_back(p);
        u_.push_back(u_new);
        is_active_[static_cast<std::size_t>(p)] = 1;
        break;
      }
      drop(drop_position);
      slack = row.rhs - row.dot(out);
    }
  }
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
