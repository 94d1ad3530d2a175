// Goldfarb-Idnani against Ipopt on many random strictly convex QPs, against the KKT conditions,
// and on problems that are infeasible by construction (a Farkas certificate exists).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>

#include "formbench/core/random.hpp"
#include "formbench/solvers/goldfarb_idnani.hpp"
#include "formbench/solvers/ipopt_qp.hpp"

namespace formbench {
namespace {

Eigen::MatrixXd random_matrix(Rng& rng, int rows, int cols) {
  Eigen::MatrixXd m(rows, cols);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) m(r, c) = rng.normal();
  return m;
}

Eigen::VectorXd random_vector(Rng& rng, int n) { return random_matrix(rng, n, 1); }

// H = B B^T + delta I with a spread of conditioning; rows through a known feasible point x0 with
// slacks that are zero (active there), small, or large (rows that never matter).
DenseQp random_feasible_qp(Rng& rng, int n, int m_eq, int m_in, bool many_inactive) {
  DenseQp qp;
  const Eigen::MatrixXd B = random_matrix(rng, n, n);
  qp.H = B * B.transpose() + rng.uniform(1e-2, 2.0) * Eigen::MatrixXd::Identity(n, n);
  qp.f = 3.0 * random_vector(rng, n);
  const Eigen::VectorXd x0 = random_vector(rng, n);
  qp.A_eq = random_matrix(rng, m_eq, n);
  qp.b_eq = qp.A_eq * x0;
  qp.G = random_matrix(rng, m_in, n);
  qp.h.resize(m_in);
  for (int k = 0; k < m_in; ++k) {
    const double u = rng.uniform01();
    double slack = u < 0.2 ? 0.0 : (u < 0.6 ? rng.uniform(0.0, 1.0) : rng.uniform(1.0, 5.0));
    if (many_inactive && rng.uniform01() < 0.8) slack = rng.uniform(20.0, 100.0);
    qp.h[k] = qp.G.row(k).dot(x0) + slack;
  }
  // Occasionally duplicate a row (degenerate, linearly dependent active rows).
  if (m_in >= 2 && rng.uniform01() < 0.2) {
    qp.G.row(m_in - 1) = qp.G.row(0);
    qp.h[m_in - 1] = qp.h[0];
  }
  return qp;
}

// Largest KKT residual of (x, nu, lambda): stationarity, sign, complementarity, feasibility.
double kkt_residual(const DenseQp& qp, const GoldfarbIdnaniSolver& solver) {
  const Eigen::VectorXd& x = solver.result().x;
  Eigen::VectorXd grad = qp.H * x + qp.f;
  if (qp.A_eq.rows() > 0) grad += qp.A_eq.transpose() * solver.equality_multipliers();
  if (qp.G.rows() > 0) grad += qp.G.transpose() * solver.inequality_multipliers();
  double worst = grad.cwiseAbs().maxCoeff() / (1.0 + qp.f.cwiseAbs().maxCoeff());
  worst = std::max(worst, qp.max_violation(x));
  for (int k = 0; k < qp.G.rows(); ++k) {
    const double lambda = solver.inequality_multipliers()[k];
    worst = std::max(worst, -lambda);
    worst = std::max(worst, std::abs(lambda * (qp.G.row(k).dot(x) - qp.h[k])));
  }
  return worst;
}

IpoptOptions tight_ipopt() {
  IpoptOptions o = default_ipopt_options();
  o["tol"] = 1e-12;
  o["max_iter"] = 500;
  o["bound_relax_factor"] = 0.0;  // Ipopt otherwise relaxes every row by 1e-8 (1 + |h|)
  // Closer to the optimum here than the adaptive update, and about 25% faster.
  o["mu_strategy"] = std::string("monotone");
  return o;
}

}  // namespace

TEST_CASE("Goldfarb-Idnani matches Ipopt on random strictly convex QPs", "[solvers][goldfarb_idnani]") {
  Rng rng(20240611);
  GoldfarbIdnaniSolver solver;
  const IpoptOptions ipopt = tight_ipopt();
  double max_diff = 0.0, max_kkt = 0.0, max_objective_gap = 0.0;
  int cases = 0, with_eq = 0, many_inactive_cases = 0, active_total = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const int n = 1 + static_cast<int>(rng.below(trial < 850 ? 8 : 20));
    const int m_eq = rng.uniform01() < 0.4 ? static_cast<int>(rng.below(std::min(n, 3) + 1)) : 0;
    const bool many_inactive = rng.uniform01() < 0.25;
    const int m_in = static_cast<int>(rng.below(many_inactive ? 120 : 3 * n + 4));
    const DenseQp qp = random_feasible_qp(rng, n, m_eq, m_in, many_inactive);
    const QpResult& gi = solver.solve(qp);
    INFO("trial " << trial << " n " << n << " m_eq " << m_eq << " m_in " << m_in << " status "
                  << to_string(gi.status) << " " << gi.message);
    REQUIRE(gi.status == QpStatus::kOptimal);
    const QpResult ref = solve_qp_ipopt(qp, ipopt);
    REQUIRE(ref.status == QpStatus::kOptimal);
    const double scale = 1.0 + ref.x.cwiseAbs().maxCoeff();
    const double diff = (gi.x - ref.x).cwiseAbs().maxCoeff() / scale;
    max_diff = std::max(max_diff, diff);
    CHECK(diff < 1e-6);
    const double kkt = kkt_residual(qp, solver);
    max_kkt = std::max(max_kkt, kkt);
    CHECK(kkt < 1e-8);
    // The exact solver is never worse than Ipopt's answer, up to what Ipopt's own row violation
    // could buy.
    const double gap = (gi.objective - ref.objective) / (1.0 + std::abs(ref.objective)) -
                       1e3 * qp.max_violation(ref.x);
    max_objective_gap = std::max(max_objective_gap, gap);
    CHECK(gap < 1e-8);
    ++cases;
    with_eq += m_eq > 0;
    many_inactive_cases += many_inactive;
    active_total += static_cast<int>(solver.active_inequalities().size());
  }
  std::printf("goldfarb_idnani vs ipopt: %d QPs (%d with equality rows, %d with many inactive rows, "
              "%d active rows in all): max |x_gi - x_ipopt| / (1 + |x|) = %.3e, max KKT residual = "
              "%.3e, max objective excess = %.3e\n",
              cases, with_eq, many_inactive_cases, active_total, max_diff, max_kkt, max_objective_gap);
  CHECK(cases >= 1000);
  CHECK(active_total > cases);  // the test exercises active rows, not only interior optima
}

TEST_CASE("Goldfarb-Idnani reports infeasible problems as infeasible", "[solvers][goldfarb_idnani]") {
  Rng rng(777);
  GoldfarbIdnaniSolver solver;
  int cases = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + static_cast<int>(rng.below(8));
    DenseQp qp = random_feasible_qp(rng, n, 0, static_cast<int>(rng.below(10)), false);
    const int kind = trial % 4;
    if (kind == 0) {
      // Farkas: rows with y >= 0, y^T G = 0 and y^T h < 0 leave no feasible x.
      const int k = 2 + static_cast<int>(rng.below(4));
      Eigen::MatrixXd rows = random_matrix(rng, k, n);
      Eigen::VectorXd y(k);
      for (int i = 0; i < k; ++i) y[i] = rng.uniform(0.1, 2.0);
      rows.row(k - 1) = -(y.head(k - 1).transpose() * rows.topRows(k - 1)) / y[k - 1];
      Eigen::VectorXd rhs = random_vector(rng, k);
      rhs[k - 1] = -(y.head(k - 1).dot(rhs.head(k - 1)) + rng.uniform(0.1, 3.0)) / y[k - 1];
      const int m = static_cast<int>(qp.G.rows());
      qp.G.conservativeResize(m + k, n);
      qp.h.conservativeResize(m + k);
      qp.G.bottomRows(k) = rows;
      qp.h.tail(k) = rhs;
    } else if (kind == 1) {
      // Two equality rows on the same normal with different right-hand sides.
      qp.A_eq = random_matrix(rng, 2, n);
      qp.A_eq.row(1) = 2.0 * qp.A_eq.row(0);
      qp.b_eq = Eigen::Vector2d(1.0, 2.0 + rng.uniform(0.1, 1.0));
    } else if (kind == 2) {
      // An equality a^T x = 1 against an inequality a^T x <= 1 - margin.
      qp.A_eq = random_matrix(rng, 1, n);
      qp.b_eq = Eigen::VectorXd::Ones(1);
      const int m = static_cast<int>(qp.G.rows());
      qp.G.conservativeResize(m + 1, n);
      qp.h.conservativeResize(m + 1);
      qp.G.row(m) = qp.A_eq.row(0) * rng.uniform(0.5, 2.0);
      qp.h[m] = qp.G.row(m).norm() / qp.A_eq.row(0).norm() * (1.0 - rng.uniform(0.05, 1.0));
    } else {
      // A row 0^T x <= negative.
      const int m = static_cast<int>(qp.G.rows());
      qp.G.conservativeResize(m + 1, n);
      qp.h.conservativeResize(m + 1);
      qp.G.row(m).setZero();
      qp.h[m] = -rng.uniform(0.01, 1.0);
    }
    const QpResult& gi = solver.solve(qp);
    INFO("trial " << trial << " kind " << kind << " status " << to_string(gi.status));
    CHECK(gi.status == QpStatus::kInfeasible);
    ++cases;
  }
  std::printf("goldfarb_idnani infeasible detection: %d provably infeasible QPs\n", cases);
}

TEST_CASE("Goldfarb-Idnani closed forms and edge cases", "[solvers][goldfarb_idnani]") {
  SECTION("projection onto a half-plane") {
    DenseQp qp;
    qp.H = 2.0 * Eigen::MatrixXd::Identity(2, 2);
    qp.f = -2.0 * Eigen::Vector2d(2.0, 1.0);  // min |x - (2, 1)|^2
    qp.G = Eigen::RowVector2d(1.0, 1.0);
    qp.h = Eigen::VectorXd::Constant(1, 1.0);  // x + y <= 1
    GoldfarbIdnaniSolver solver;
    const QpResult& r = solver.solve(qp);
    REQUIRE(r.ok());
    CHECK(r.x[0] == Approx(1.0).margin(1e-12));
    CHECK(r.x[1] == Approx(0.0).margin(1e-12));
    // 2 (x - (2, 1)) + lambda (1, 1) = 0 at x = (1, 0) gives lambda = 2.
    CHECK(solver.inequality_multipliers()[0] == Approx(2.0).margin(1e-12));
  }
  SECTION("redundant consistent equality rows are accepted") {
    DenseQp qp;
    qp.H = Eigen::MatrixXd::Identity(3, 3);
    qp.f = Eigen::Vector3d(1.0, -2.0, 0.5);
    qp.A_eq.resize(2, 3);
    qp.A_eq << 1, 1, 1, 2, 2, 2;
    qp.b_eq = Eigen::Vector2d(1.0, 2.0);
    const QpResult r = solve_qp_goldfarb_idnani(qp);
    REQUIRE(r.ok());
    // Closed form: x = -f + mu 1 with sum x = 1.
    const double mu = (1.0 + qp.f.sum()) / 3.0;
    CHECK((r.x - (-qp.f + mu * Eigen::Vector3d::Ones())).norm() < 1e-12);
  }
  SECTION("H not positive definite") {
    DenseQp qp;
    qp.H = Eigen::Vector2d(1.0, -1.0).asDiagonal();
    qp.f = Eigen::Vector2d::Zero();
    CHECK(solve_qp_goldfarb_idnani(qp).status == QpStatus::kNumericalError);
  }
  SECTION("size mismatch throws") {
    DenseQp qp;
    qp.H = Eigen::MatrixXd::Identity(2, 2);
    qp.f = Eigen::Vector3d::Zero();
    CHECK_THROWS_AS(solve_qp_goldfarb_idnani(qp), std::invalid_argument);
  }
  SECTION("iteration limit is reported, not a wrong optimum") {
    Rng rng(5);
    const DenseQp qp = random_feasible_qp(rng, 6, 0, 30, false);
    const QpResult full = solve_qp_goldfarb_idnani(qp);
    REQUIRE(full.ok());
    REQUIRE(full.iterations > 2);
    GoldfarbIdnaniOptions o;
    o.max_iterations = 1;
    CHECK(solve_qp_goldfarb_idnani(qp, o).status == QpStatus::kIterationLimit);
  }
  SECTION("options are validated") {
    GoldfarbIdnaniOptions o;
    o.feasibility_tolerance = -1.0;
    CHECK_THROWS_AS(o.validate(), std::invalid_argument);
    CHECK_THROWS_AS(GoldfarbIdnaniSolver(o), std::invalid_argument);
  }
}

}  // namespace formbench
