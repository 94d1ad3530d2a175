// ProjectionQpSolver (Goldfarb-Idnani for H = 2I with two-robot rows) against the dense
// Goldfarb-Idnani solver and Ipopt, its KKT conditions, hints, and infeasible problems.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>

#include "formbench/core/random.hpp"
#include "formbench/sim/projection_qp.hpp"
#include "formbench/solvers/goldfarb_idnani.hpp"
#include "formbench/solvers/ipopt_qp.hpp"

namespace formbench {
namespace {

// Random rows through a feasible point U0 (slack 0, small or large), touching one or two robots.
std::vector<ProjectionRow> random_rows(Rng& rng, int n_robots, int m, const Eigen::Matrix2Xd& U0) {
  std::vector<ProjectionRow> rows;
  for (int k = 0; k < m; ++k) {
    ProjectionRow row;
    row.robot_a = static_cast<int>(rng.below(static_cast<std::uint64_t>(n_robots)));
    row.coef_a = Eigen::Vector2d(rng.normal(), rng.normal());
    if (n_robots > 1 && rng.uniform01() < 0.7) {
      do {
        row.robot_b = static_cast<int>(rng.below(static_cast<std::uint64_t>(n_robots)));
      } while (row.robot_b == row.robot_a);
      row.coef_b = rng.uniform01() < 0.5 ? Eigen::Vector2d(-row.coef_a)
                                         : Eigen::Vector2d(rng.normal(), rng.normal());
    }
    const double u = rng.uniform01();
    const double slack = u < 0.3 ? 0.0 : (u < 0.7 ? rng.uniform(0.0, 0.3) : rng.uniform(1.0, 10.0));
    row.rhs = row.dot(U0) + slack;
    rows.push_back(row);
  }
  return rows;
}

Eigen::Matrix2Xd random_velocities(Rng& rng, int n, double scale) {
  Eigen::Matrix2Xd U(2, n);
  for (int i = 0; i < n; ++i) U.col(i) << scale * rng.normal(), scale * rng.normal();
  return U;
}

}  // namespace

TEST_CASE("projection QP matches dense Goldfarb-Idnani and Ipopt", "[sim][projection_qp]") {
  Rng rng(4242);
  ProjectionQpSolver solver;
  GoldfarbIdnaniSolver dense;
  IpoptOptions ipopt = default_ipopt_options();
  ipopt["tol"] = 1e-12;
  ipopt["bound_relax_factor"] = 0.0;  // Ipopt otherwise relaxes every row by 1e-8 (1 + |b|)
  double max_dense = 0.0, max_ipopt = 0.0, max_kkt = 0.0;
  int cases = 0, ipopt_cases = 0;
  Eigen::Matrix2Xd out;
  for (int trial = 0; trial < 600; ++trial) {
    const int n = 1 + static_cast<int>(rng.below(trial < 500 ? 8 : 25));
    const int m = static_cast<int>(rng.below(static_cast<std::uint64_t>(6 * n + 3)));
    const Eigen::Matrix2Xd U0 = random_velocities(rng, n, 0.5);
    const std::vector<ProjectionRow> rows = random_rows(rng, n, m, U0);
    const Eigen::Matrix2Xd nominal = random_velocities(rng, n, 1.0);
    INFO("trial " << trial << " robots " << n << " rows " << m);
    REQUIRE(solver.solve(rows, nominal, out) == QpStatus::kOptimal);
    const DenseQp qp = ProjectionQpSolver::to_dense(rows, nominal);
    const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(out.data(), 2 * n);
    const QpResult& ref = dense.solve(qp);
    REQUIRE(ref.ok());
    const double diff = (x - ref.x).cwiseAbs().maxCoeff();
    max_dense = std::max(max_dense, diff);
    CHECK(diff < 1e-9);
    // KKT with the solver's own multipliers: 2 (U - U_hat) + sum lambda_k g_k = 0, lambda >= 0.
    Eigen::Matrix2Xd stationarity = 2.0 * (out - nominal);
    const std::vector<double> lambda = solver.multipliers();
    for (std::size_t j = 0; j < lambda.size(); ++j) {
      const ProjectionRow& row = rows[static_cast<std::size_t>(solver.active_rows()[j])];
      CHECK(lambda[j] >= -1e-12);
      stationarity.col(row.robot_a) += lambda[j] * row.coef_a;
      if (row.robot_b >= 0) stationarity.col(row.robot_b) += lambda[j] * row.coef_b;
    }
    const double kkt = std::max(stationarity.cwiseAbs().maxCoeff(), qp.max_violation(x));
    max_kkt = std::max(max_kkt, kkt);
    CHECK(kkt < 1e-9);
    if (trial % 5 == 0) {
      const QpResult ip = solve_qp_ipopt(qp, ipopt);
      REQUIRE(ip.ok());
      const double d = (x - ip.x).cwiseAbs().maxCoeff();
      max_ipopt = std::max(max_ipopt, d);
      CHECK(d < 1e-6);
      ++ipopt_cases;
    }
    // A hint (any subset of rows) changes the path, never the answer.
    std::vector<int> hint;
    for (int k = 0; k < m; ++k)
      if (rng.uniform01() < 0.3) hint.push_back(k);
    Eigen::Matrix2Xd hinted;
    REQUIRE(solver.solve(rows, nominal, hinted, &hint) == QpStatus::kOptimal);
    CHECK((hinted - out).cwiseAbs().maxCoeff() < 1e-9);
    ++cases;
  }
  std::printf("projection qp: %d problems, max |U - U_dense_gi| = %.3e, max KKT residual = %.3e, "
              "max |U - U_ipopt| = %.3e over %d\n", cases, max_dense, max_kkt, max_ipopt, ipopt_cases);
}

TEST_CASE("projection QP detects infeasible rows", "[sim][projection_qp]") {
  Rng rng(99);
  ProjectionQpSolver solver;
  Eigen::Matrix2Xd out;
  int cases = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + static_cast<int>(rng.below(6));
    const Eigen::Matrix2Xd U0 = random_velocities(rng, n, 0.5);
    std::vector<ProjectionRow> rows = random_rows(rng, n, static_cast<int>(rng.below(12)), U0);
    // Farkas: rows g, -g/2 with rhs b and -b/2 - margin: 1 * (g.U) + 2 * (-g.U/2) = 0 <= b - b - 2 margin.
    ProjectionRow a;
    a.robot_a = 0;
    a.coef_a = Eigen::Vector2d(rng.normal(), rng.normal());
    a.robot_b = 1;
    a.coef_b = Eigen::Vector2d(rng.normal(), rng.normal());
    a.rhs = rng.normal();
    ProjectionRow b = a;
    b.coef_a *= -0.5;
    b.coef_b *= -0.5;
    b.rhs = -0.5 * a.rhs - rng.uniform(1e-3, 1.0);
    rows.insert(rows.begin() + static_cast<long>(rng.below(rows.size() + 1)), a);
    rows.insert(rows.begin() + static_cast<long>(rng.below(rows.size() + 1)), b);
    if (trial % 3 == 0) {  // and a zero row with a negative right-hand side (robots on top of each other)
      ProjectionRow zero;
      zero.robot_a = 0;
      zero.robot_b = 1;
      zero.rhs = -1e-3;
      rows.push_back(zero);
    }
    CHECK(solver.solve(rows, random_velocities(rng, n, 1.0), out) == QpStatus::kInfeasible);
    ++cases;
  }
  std::printf("projection qp: %d provably infeasible problems detected\n", cases);
  ProjectionRow bad;
  bad.robot_a = 0;
  bad.robot_b = 0;
  CHECK_THROWS_AS(solver.solve({bad}, Eigen::Matrix2Xd::Zero(2, 2), out), std::invalid_argument);
  // Two independent violated rows need two iterations: a cap of one is reported as such.
  GoldfarbIdnaniOptions options;
  options.max_iterations = 1;
  ProjectionQpSolver capped(options);
  ProjectionRow first;
  first.robot_a = 0;
  first.coef_a = Eigen::Vector2d(1.0, 0.0);
  first.rhs = -1.0;
  ProjectionRow second = first;
  second.robot_a = 1;
  second.coef_a = Eigen::Vector2d(0.0, 1.0);
  CHECK(capped.solve({first, second}, Eigen::Matrix2Xd::Zero(2, 2), out) == QpStatus::kIterationLimit);
  REQUIRE(solver.solve({first, second}, Eigen::Matrix2Xd::Zero(2, 2), out) == QpStatus::kOptimal);
  CHECK(out(0, 0) == Approx(-1.0));
  CHECK(out(1, 1) == Approx(-1.0));
}

}  // namespace formbench
