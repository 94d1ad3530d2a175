// Barrier certificate invariants through the full pipeline (look-ahead map, certificate,
// unicycle sim), exactness at N = 50 against Ipopt and dense Goldfarb-Idnani, and the
// infeasible-QP policy.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <numbers>

#include "formbench/core/random.hpp"
#include "formbench/sim/barrier_certificate.hpp"
#include "formbench/sim/lookahead.hpp"
#include "formbench/sim/si_position_controller.hpp"
#include "formbench/sim/unicycle_sim.hpp"
#include "formbench/solvers/goldfarb_idnani.hpp"
#include "formbench/solvers/ipopt_qp.hpp"

namespace formbench {
namespace {

// Drives robots to fixed goals: SI position controller on the look-ahead points, certificate,
// look-ahead map back to (v, w), Robotarium step. Records the smallest distances seen.
struct Pipeline {
  Pipeline(Eigen::Matrix3Xd poses, Eigen::Matrix2Xd goals_in, std::vector<Vec2> obstacles_in,
           BarrierCertificateConfig cfg = {})
      : certificate(cfg, Arena{}), sim(std::move(poses)), goals(std::move(goals_in)),
        obstacles(std::move(obstacles_in)) {}

  void run(int steps) {
    const RobotariumConstants& c = sim.constants();
    for (int k = 0; k < steps; ++k) {
      lookahead_points(sim.poses(), c.projection_distance_m, points);
      record(points);
      si_position_controller(points, goals, 1.0, 0.2, nominal);
      const CertificateStatus status = certificate.apply(points, nominal, obstacles, certified);
      if (status != CertificateStatus::kOptimal) ++failures;
      si_to_unicycle(sim.poses(), certified, c.projection_distance_m, c.angular_velocity_limit_rad_s, vw);
      sim.step(vw);
    }
    lookahead_points(sim.poses(), c.projection_distance_m, points);
    record(points);
  }

  void record(const Eigen::Matrix2Xd& p) {
    for (Eigen::Index i = 0; i < p.cols(); ++i) {
      for (Eigen::Index j = i + 1; j < p.cols(); ++j)
        min_pair_distance = std::min(min_pair_distance, (p.col(i) - p.col(j)).norm());
      for (const Vec2& o : obstacles) min_obstacle_distance = std::min(min_obstacle_distance, (p.col(i) - o).norm());
      max_abs_x = std::max(max_abs_x, std::abs(p(0, i)));
      max_abs_y = std::max(max_abs_y, std::abs(p(1, i)));
    }
  }

  BarrierCertificate certificate;
  UnicycleSim sim;
  Eigen::Matrix2Xd goals;
  std::vector<Vec2> obstacles;
  Eigen::Matrix2Xd points, nominal, certified, vw;
  double min_pair_distance = std::numeric_limits<double>::infinity();
  double min_obstacle_distance = std::numeric_limits<double>::infinity();
  double max_abs_x = 0.0, max_abs_y = 0.0;
  int failures = 0;
};

double max_row_violation(const std::vector<ProjectionRow>& rows, const Eigen::Matrix2Xd& U) {
  double worst = 0.0;
  for (const ProjectionRow& row : rows) worst = std::max(worst, row.dot(U) - row.rhs);
  return worst;
}

// N look-ahead points at least `spacing` apart, inside the walls of the certificate.
Eigen::Matrix2Xd spread_points(Rng& rng, int n, double spacing) {
  Eigen::Matrix2Xd p(2, n);
  int placed = 0;
  while (placed < n) {
    const Vec2 q(rng.uniform(-1.45, 1.45), rng.uniform(-0.85, 0.85));
    bool ok = true;
    for (int i = 0; i < placed && ok; ++i) ok = (p.col(i) - q).norm() >= spacing;
    if (ok) p.col(placed++) = q;
  }
  return p;
}

}  // namespace

TEST_CASE("certificate keeps head-on robots apart for 3000 steps", "[sim][barrier]") {
  // With the default gain the cubic barrier lets robots creep towards each other; large gains let
  // them close in at full speed, so the discrete-time and unicycle-map errors show.
  const double tolerance = 2e-3;
  for (double gain : {100.0, 1e4, 1e6}) {
    for (double offset : {0.0, 0.01, 0.05}) {
      Eigen::Matrix3Xd poses(3, 2);
      poses.col(0) << -0.6, offset, 0.0;
      poses.col(1) << 0.6, -offset, std::numbers::pi;
      Eigen::Matrix2Xd goals(2, 2);
      goals.col(0) << 0.7, 0.0;
      goals.col(1) << -0.7, 0.0;
      BarrierCertificateConfig cfg;
      cfg.barrier_gain = gain;
      Pipeline pipe(poses, goals, {}, cfg);
      pipe.run(3000);
      std::printf("head-on (gain %.0e, offset %.2f): min look-ahead distance %.6f (safety radius 0.17), "
                  "collisions %ld, certificate failures %d\n",
                  gain, offset, pipe.min_pair_distance, pipe.sim.safety().counts().collision, pipe.failures);
      CHECK(pipe.failures == 0);
      CHECK(pipe.min_pair_distance >= 0.17 - tolerance);
      // The robots did approach each other: the certificate, not distance, kept them apart.
      CHECK(pipe.min_pair_distance < 0.3);
    }
  }
}

TEST_CASE("certificate stops a robot driven at a wall inside it", "[sim][barrier]") {
  for (const Vec2& goal : {Vec2(3.0, 0.0), Vec2(-3.0, 0.3), Vec2(0.2, 2.0), Vec2(3.0, -2.0)}) {
    Eigen::Matrix3Xd poses(3, 1);
    poses.col(0) << 0.0, 0.0, std::atan2(goal.y(), goal.x());
    Eigen::Matrix2Xd goals(2, 1);
    goals.col(0) = goal;
    Pipeline pipe(poses, goals, {});
    pipe.run(3000);
    std::printf("wall (goal %.1f, %.1f): max |x| %.5f (wall 1.515), max |y| %.5f (wall 0.915)\n",
                goal.x(), goal.y(), pipe.max_abs_x, pipe.max_abs_y);
    CHECK(pipe.failures == 0);
    CHECK(pipe.max_abs_x <= 1.6 - 0.17 / 2 + 1e-3);
    CHECK(pipe.max_abs_y <= 1.0 - 0.17 / 2 + 1e-3);
    CHECK(pipe.sim.safety().counts().boundary == 0);
    // It got to the wall it was driven at.
    if (std::abs(goal.x()) > 1.6) CHECK(pipe.max_abs_x > 1.45);
    if (std::abs(goal.y()) > 1.0) CHECK(pipe.max_abs_y > 0.85);
  }
}

TEST_CASE("obstacle rows keep a robot away from a static point", "[sim][barrier]") {
  for (double offset : {0.0, 0.03}) {
    Eigen::Matrix3Xd poses(3, 1);
    poses.col(0) << -0.8, 0.0, 0.0;
    Eigen::Matrix2Xd goals(2, 1);
    goals.col(0) << 0.8, 0.0;
    Pipeline pipe(poses, goals, {Vec2(0.0, offset)});
    pipe.run(3000);
    std::printf("obstacle (offset %.2f): min distance to the point %.6f (radius 0.17)\n", offset,
                pipe.min_obstacle_distance);
    CHECK(pipe.failures == 0);
    CHECK(pipe.min_obstacle_distance >= 0.17 - 2e-3);
    CHECK(pipe.min_obstacle_distance < 0.3);
  }
  // Without the point the same robot drives straight through where it was.
  Eigen::Matrix3Xd poses(3, 1);
  poses.col(0) << -0.8, 0.0, 0.0;
  Eigen::Matrix2Xd goals(2, 1);
  goals.col(0) << 0.8, 0.0;
  Pipeline free_run(poses, goals, {});
  free_run.obstacles.clear();
  free_run.run(600);
  CHECK(free_run.sim.poses()(0, 0) > 0.5);
}

TEST_CASE("certificate at N = 50 is the exact QP optimum", "[sim][barrier]") {
  Rng rng(50);
  const BarrierCertificateConfig cfg;
  const Arena arena;
  BarrierCertificate certificate(cfg, arena);
  GoldfarbIdnaniSolver dense;
  IpoptOptions ipopt = default_ipopt_options();
  ipopt["tol"] = 1e-12;
  ipopt["bound_relax_factor"] = 0.0;
  Eigen::Matrix2Xd certified;
  double max_ipopt = 0.0, max_dense = 0.0, max_violation = 0.0;
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::Matrix2Xd points = spread_points(rng, 50, 0.18);
    Eigen::Matrix2Xd nominal(2, 50);
    for (int i = 0; i < 50; ++i) nominal.col(i) << rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3);
    const std::vector<Vec2> obstacles{Vec2(rng.uniform(-1, 1), rng.uniform(-0.5, 0.5))};
    REQUIRE(certificate.apply(points, nominal, obstacles, certified) == CertificateStatus::kOptimal);
    REQUIRE(certificate.last_rows().size() == 1225u + 200u + 50u);
    max_violation = std::max(max_violation, max_row_violation(certificate.last_rows(), certified));
    const DenseQp qp = barrier_certificate_qp(cfg, arena, points, nominal, obstacles);
    const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(certified.data(), 100);
    const QpResult& gi = dense.solve(qp);
    REQUIRE(gi.ok());
    max_dense = std::max(max_dense, (x - gi.x).cwiseAbs().maxCoeff());
    // Ipopt (dense Jacobian) on all 1475 rows takes a minute, so it gets the rows with a small
    // right-hand side only (near pairs, near walls). Its optimum of that relaxation satisfies
    // every dropped row too, so it is the optimum of the full QP.
    std::vector<ProjectionRow> near_rows;
    for (const ProjectionRow& row : certificate.last_rows())
      if (row.rhs < 2.0) near_rows.push_back(row);
    Eigen::Matrix2Xd scaled;
    scale_to_magnitude(nominal, cfg.magnitude_limit_m_s, scaled);
    const QpResult ref = solve_qp_ipopt(ProjectionQpSolver::to_dense(near_rows, scaled), ipopt);
    REQUIRE(ref.ok());
    CHECK(qp.max_violation(ref.x) < 1e-9);
    CHECK(near_rows.size() < certificate.last_rows().size() / 2);
    max_ipopt = std::max(max_ipopt, (x - ref.x).cwiseAbs().maxCoeff());
    std::printf("N = 50 case %d: %zu active rows, %d iterations\n", trial,
                certificate.last_active_rows().size(), certificate.last_iterations());
    CHECK(certificate.last_active_rows().size() >= 3);
  }
  std::printf("N = 50: max row violation %.3e, max |U - U_ipopt| %.3e, max |U - U_dense_gi| %.3e\n",
              max_violation, max_ipopt, max_dense);
  CHECK(max_violation < 1e-9);
  CHECK(max_ipopt < 1e-6);
  CHECK(max_dense < 1e-9);
}

TEST_CASE("N = 50 trajectory: warm start changes nothing, every step optimal", "[sim][barrier]") {
  Rng rng(7);
  const int n = 50;
  Eigen::Matrix3Xd poses(3, n);
  const Eigen::Matrix2Xd start = spread_points(rng, n, 0.2);
  for (int i = 0; i < n; ++i) poses.col(i) << start(0, i), start(1, i), rng.uniform(-3.1, 3.1);
  const Eigen::Matrix2Xd goals = spread_points(rng, n, 0.2);
  BarrierCertificateConfig cold_cfg;
  cold_cfg.warm_start = false;
  BarrierCertificate cold(cold_cfg, Arena{});
  Pipeline pipe(poses, goals, {});
  Eigen::Matrix2Xd cold_out;
  double max_diff = 0.0, max_violation = 0.0, total_ms = 0.0, worst_ms = 0.0;
  std::size_t max_active = 0;
  const int steps = 300;
  const RobotariumConstants& c = pipe.sim.constants();
  for (int k = 0; k < steps; ++k) {
    lookahead_points(pipe.sim.poses(), c.projection_distance_m, pipe.points);
    si_position_controller(pipe.points, pipe.goals, 1.0, 0.2, pipe.nominal);
    const auto t0 = std::chrono::steady_clock::now();
    const CertificateStatus status = pipe.certificate.apply(pipe.points, pipe.nominal, {}, pipe.certified);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    total_ms += ms;
    worst_ms = std::max(worst_ms, ms);
    REQUIRE(status == CertificateStatus::kOptimal);
    REQUIRE(cold.apply(pipe.points, pipe.nominal, {}, cold_out) == CertificateStatus::kOptimal);
    max_diff = std::max(max_diff, (cold_out - pipe.certified).cwiseAbs().maxCoeff());
    max_violation = std::max(max_violation, max_row_violation(pipe.certificate.last_rows(), pipe.certified));
    max_active = std::max(max_active, pipe.certificate.last_active_rows().size());
    si_to_unicycle(pipe.sim.poses(), pipe.certified, c.projection_distance_m, c.angular_velocity_limit_rad_s, pipe.vw);
    pipe.sim.step(pipe.vw);
  }
  std::printf("N = 50 trajectory, %d steps: warm vs cold max diff %.3e, max row violation %.3e, "
              "max active rows %zu, warm-start certificate %.3f ms/call mean, %.3f ms worst\n",
              steps, max_diff, max_violation, max_active, total_ms / steps, worst_ms);
  CHECK(max_diff < 1e-9);
  CHECK(max_violation < 1e-9);
  CHECK(max_active >= 5);
}

TEST_CASE("infeasible certificate QP: policy, status and count", "[sim][barrier]") {
  // Look-ahead point beyond the y wall (0.95 > 0.915: must move down) with a static point 0.1 m
  // below it (inside 0.17: must move up): the two rows contradict each other.
  Eigen::Matrix2Xd points(2, 2), nominal(2, 2), certified;
  points.col(0) << 0.0, 0.95;
  points.col(1) << -1.0, 0.0;
  nominal.col(0) << 0.0, 0.5;  // longer than 0.2: scaled to (0, 0.2)
  nominal.col(1) << 0.1, 0.0;
  const std::vector<Vec2> obstacles{Vec2(0.0, 0.85)};
  BarrierCertificateConfig cfg;
  BarrierCertificate stop(cfg, Arena{});
  CHECK(stop.apply(points, nominal, obstacles, certified) == CertificateStatus::kInfeasible);
  CHECK(certified.isZero(0.0));
  CHECK(stop.infeasible_count() == 1);
  CHECK(stop.calls() == 1);
  // Without the static point the same robots are certified.
  CHECK(stop.apply(points, nominal, {}, certified) == CertificateStatus::kOptimal);
  CHECK(certified(1, 0) < 0.0);  // pushed back inside the wall
  CHECK(stop.infeasible_count() == 1);

  cfg.on_infeasible = InfeasibleCertificatePolicy::kPassNominal;
  BarrierCertificate pass(cfg, Arena{});
  CHECK(pass.apply(points, nominal, obstacles, certified) == CertificateStatus::kInfeasible);
  CHECK(certified(0, 0) == 0.0);
  CHECK(certified(1, 0) == Approx(0.2));
  CHECK(certified(0, 1) == Approx(0.1));

  // Two robots on the same look-ahead point: the pair row reads 0 <= gamma (-Ds^2)^3 < 0.
  Eigen::Matrix2Xd same(2, 2);
  same.col(0) << 0.3, 0.3;
  same.col(1) << 0.3, 0.3;
  CHECK(stop.apply(same, Eigen::Matrix2Xd::Zero(2, 2), {}, certified) == CertificateStatus::kInfeasible);
  CHECK(stop.infeasible_count() == 2);
  CHECK(std::string(to_string(stop.last_status())) == "infeasible");
  CHECK(enum_from_string<InfeasibleCertificatePolicy>("pass_nominal") == InfeasibleCertificatePolicy::kPassNominal);
  CHECK_FALSE(enum_from_string<InfeasibleCertificatePolicy>("zero").has_value());
}

TEST_CASE("certificate edge cases and config checks", "[sim][barrier]") {
  BarrierCertificate certificate(BarrierCertificateConfig{}, Arena{});
  Eigen::Matrix2Xd certified;
  CHECK(certificate.apply(Eigen::Matrix2Xd(2, 0), Eigen::Matrix2Xd(2, 0), {}, certified) ==
        CertificateStatus::kOptimal);
  CHECK(certified.cols() == 0);
  // One robot far from the walls: only the pre-scaling acts.
  Eigen::Matrix2Xd one(2, 1), fast(2, 1);
  one << 0.0, 0.0;
  fast << 0.3, 0.4;
  CHECK(certificate.apply(one, fast, {}, certified) == CertificateStatus::kOptimal);
  CHECK(certified(0, 0) == Approx(0.12));
  CHECK(certified(1, 0) == Approx(0.16));
  CHECK_THROWS_AS(certificate.apply(one, Eigen::Matrix2Xd(2, 2), {}, certified), std::invalid_argument);
  fast(0, 0) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(certificate.apply(one, fast, {}, certified), std::invalid_argument);
  BarrierCertificateConfig bad;
  bad.safety_radius_m = -0.1;
  CHECK_THROWS_AS(BarrierCertificate(bad, Arena{}), std::invalid_argument);
  // boundary = false drops the 4 wall rows per robot.
  BarrierCertificateConfig no_walls;
  no_walls.boundary = false;
  std::vector<ProjectionRow> rows;
  build_barrier_rows(no_walls, Arena{}, Eigen::Matrix2Xd::Zero(2, 3), {Vec2(1.0, 1.0)}, rows);
  CHECK(rows.size() == 3u + 3u);
}

}  // namespace formbench
