#pragma once
// The Goldfarb-Idnani dual active-set iteration, written once for every exact QP solver of
// formbench (GoldfarbIdnaniSolver for a DenseQp, ProjectionQpSolver for the barrier certificate).
//
//   minimize 1/2 x^T H x + f^T x  subject to rows g_k . x <= h_k  (H positive definite)
//
// D. Goldfarb and A. Idnani, Math. Programming 27 (1983). Every iterate is dual feasible: pick
// the most violated row p (violation per unit row norm), then repeat
//   directions:  r = dual step of the active multipliers, z = primal step (H^{-1} metric),
//                |z|^2 = the part of g_p outside the span of the active rows (0 = dependent)
//   step:        t1 = min over active j with r_j > 0 of u_j / r_j (the row that would drop),
//                t2 = -slack_p / |z|^2 (the step that satisfies row p), t = min(t1, t2)
//   update:      u -= t r, u_p += t, x += t z; drop row j when t = t1, else add row p
// until no row is violated (then the KKT conditions hold and x is the exact optimum) or t is
// infinite (no x satisfies the rows). How the active rows are factorised and how a row is
// stored are the solver's own (a dense QR of J = L^{-T} Q, or the Cholesky factor of the active
// rows' Gram matrix for H = 2I); this class holds the active set, the multipliers and the steps.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "formbench/solvers/dense_qp.hpp"

namespace formbench {

struct GoldfarbIdnaniOptions {
  /// Iteration cap (each add or drop of a row is one iteration); 0 means 100 + 10 (n + rows).
  int max_iterations = 0;
  /// Row k is violated when g_k x - h_k > tol (1 + |h_k| + |g_k| max_i |x_i|) (the same for an
  /// equality row's |A_k x - b_k|).
  double feasibility_tolerance = 1e-10;
  /// A new row counts as linearly dependent on the active ones when its component outside their
  /// span is at most this fraction of its norm (both in the H^{-1} metric).
  double dependence_tolerance = 1e-6;
  /// Throws std::invalid_argument naming the field.
  void validate() const;
  /// max_iterations, or its automatic value for `variables` unknowns and `rows` rows.
  int iteration_cap(int variables, int rows) const {
    return max_iterations > 0 ? max_iterations : 100 + 10 * (variables + rows);
  }
};

/// max_i |x_i|, 0 for an empty x: the iterate's scale in the violation test.
template <class Derived>
double max_abs_entry(const Eigen::MatrixBase<Derived>& x) {
  return x.size() > 0 ? x.cwiseAbs().maxCoeff() : 0.0;
}

/// |z|^2 of a new row and the squared norm of the whole row, in the solver's metric.
struct RowDirectionNorms {
  double outside_squared = 0.0;
  double full_squared = 0.0;
};

/// The iteration above. `Rows` (CRTP) supplies the row set and the factorisation:
///   double scan_scale()              max_abs_entry(x), once per scan for violated rows
///   double residual(int k) const     g_k x - h_k (positive when row k is violated)
///   double row_norm(int k) const     |g_k|
///   double rhs(int k) const          h_k
///   double slack(int k) const        h_k - g_k x
///   void begin_row(int k)            row k is the one to be added next
///   RowDirectionNorms directions(int q)  fill r_.head(q) for the current row
///   void primal_step(double t)       x += t z for the current row
///   void add_factor(double zn)       the current row joins the factor at position q
///   void drop_factor(int position)   the row at `position` leaves the factor
/// Active positions may hold rows with negative ids (a dense QP's equality rows); the first
/// `fixed_` positions are never dropped.
template <class Rows>
class GoldfarbIdnaniCore {
 public:
  explicit GoldfarbIdnaniCore(GoldfarbIdnaniOptions options) : options_(options) { options_.validate(); }

  const GoldfarbIdnaniOptions& options() const { return options_; }
  int iterations() const { return iterations_; }
  /// The row at each active position, in the order the rows were added.
  const std::vector<int>& active_rows() const { return active_; }
  /// The multiplier of each active position (for the objective 1/2 x^T H x + f^T x).
  const std::vector<double>& active_multipliers() const { return u_; }
  /// The row whose addition proved the problem infeasible (after kInfeasible).
  int infeasible_row() const { return infeasible_row_; }

 protected:
  /// Empty active set for `rows` inequality rows; room for `capacity` active rows, so that
  /// later solves of the same size do not allocate. `remember_violated`: choose the next row
  /// among the rows the last full scan found violated before scanning all rows again.
  void reset(int rows, int capacity, bool remember_violated) {
    iterations_ = 0;
    fixed_ = 0;
    infeasible_row_ = -1;
    remember_violated_ = remember_violated;
    active_.clear();
    u_.clear();
    active_.reserve(static_cast<std::size_t>(capacity));
    u_.reserve(static_cast<std::size_t>(capacity));
    is_active_.assign(static_cast<std::size_t>(rows), 0);
    candidates_.clear();
    candidates_.reserve(static_cast<std::size_t>(rows));
    if (r_.size() < capacity) r_.resize(capacity);
  }

  /// |z|^2 for the current row against the q active rows, 0 when it depends on them.
  double direction(int q) {
    const RowDirectionNorms n = rows().directions(q);
    const double dep = options_.dependence_tolerance;
    return n.outside_squared > dep * dep * n.full_squared ? n.outside_squared : 0.0;
  }

  /// u_j -= t r_j over the q active positions.
  void dual_step(double t, int q) {
    for (int j = 0; j < q; ++j) u_[static_cast<std::size_t>(j)] -= t * r_[j];
  }

  /// The current row joins the active set with multiplier `u` (zn: its direction()).
  void add(int row, double u, double zn) {
    rows().add_factor(zn);
    active_.push_back(row);
    u_.push_back(u);
    if (row >= 0) is_active_[static_cast<std::size_t>(row)] = 1;
  }

  void drop(int position) {
    rows().drop_factor(position);
    const int row = active_[static_cast<std::size_t>(position)];
    if (row >= 0) is_active_[static_cast<std::size_t>(row)] = 0;
    active_.erase(active_.begin() + position);
    u_.erase(u_.begin() + position);
  }

  /// Add the most violated row until none is violated: kOptimal, kInfeasible or kIterationLimit.
  QpStatus add_violated_rows(int max_iterations) {
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    for (;;) {
      if (iterations_ >= max_iterations) return QpStatus::kIterationLimit;
      const double scale = rows().scan_scale();
      double violation = 0.0;
      int p = most_violated(false, scale, violation);
      if (p < 0) p = most_violated(true, scale, violation);
      if (p < 0) return QpStatus::kOptimal;

      rows().begin_row(p);
      double slack = -violation;  // h_p - g_p x, negative while violated
      double u_new = 0.0;
      for (;;) {
        if (++iterations_ > max_iterations) return QpStatus::kIterationLimit;
        const int q = static_cast<int>(active_.size());
        const double zn = direction(q);
        double t1 = kInfinity;  // longest dual step keeping the active multipliers >= 0
        int drop_position = -1;
        for (int j = fixed_; j < q; ++j) {
          const double u = u_[static_cast<std::size_t>(j)];
          if (r_[j] > 0.0 && u / r_[j] < t1) {
            t1 = u / r_[j];
            drop_position = j;
          }
        }
        const double t2 = zn > 0.0 ? -slack / zn : kInfinity;  // the step that satisfies row p
        const double t = std::min(t1, t2);
        if (t == kInfinity) {
          infeasible_row_ = p;
          return QpStatus::kInfeasible;
        }
        dual_step(t, q);
        u_new += t;
        if (zn == 0.0) {  // row p lies in the span of the active rows: dual step only
          drop(drop_position);
          continue;
        }
        rows().primal_step(t);
        if (t2 <= t1) {
          add(p, u_new, zn);
          break;
        }
        drop(drop_position);
        slack = rows().slack(p);
      }
    }
  }

  std::vector<int> active_;      ///< row per active position
  std::vector<double> u_;        ///< multiplier per active position
  std::vector<char> is_active_;  ///< per inequality row
  std::vector<int> candidates_;  ///< rows checked before a full scan
  Eigen::VectorXd r_;            ///< dual step direction per active position
  int fixed_ = 0;                ///< leading active positions that never drop
  int iterations_ = 0;           ///< adds and drops so far

 private:
  Rows& rows() { return static_cast<Rows&>(*this); }

  // The best violated row so far of a scan.
  struct Scan {
    int best = -1;
    double worst = 0.0;      ///< its violation per unit row norm
    double violation = 0.0;  ///< its violation
  };

  // The most violated row (violation per unit row norm) among the candidates or, with
  // `scan_all`, among all rows; a full scan makes every violated row a candidate when asked to.
  int most_violated(bool scan_all, double scale, double& violation_of_best) {
    Scan scan;
    if (scan_all) {
      candidates_.clear();
      const int m = static_cast<int>(is_active_.size());
      for (int k = 0; k < m; ++k)
        if (consider(k, scale, scan) && remember_violated_) candidates_.push_back(k);
    } else {
      for (int k : candidates_) consider(k, scale, scan);
    }
    violation_of_best = scan.violation;
    return scan.best;
  }

  // Whether row k is violated; keeps the most violated in `scan`. Inlined into both loops of
  // most_violated (the certificate's hot loop).
  [[gnu::always_inline]] inline bool consider(int k, double scale, Scan& scan) {
    if (is_active_[static_cast<std::size_t>(k)]) return false;
    const double violation = rows().residual(k);
    const double norm = rows().row_norm(k);
    if (!(violation > options_.feasibility_tolerance * (1.0 + std::abs(rows().rhs(k)) + norm * scale)))
      return false;
    const double score = violation / std::max(norm, 1e-300);
    if (score > scan.worst) {
      scan.worst = score;
      scan.best = k;
      scan.violation = violation;
    }
    return true;
  }

  GoldfarbIdnaniOptions options_;
  int infeasible_row_ = -1;
  bool remember_violated_ = false;
};

}  // namespace formbench
