// Lyapunov formation controller: the least-squares solve against closed forms, the Lyapunov
// derivative identity dV/dt = -k|Pe|^2 + e^T (I-P) B2^T ds/dt against finite differences, and
// closed-loop single-integrator runs (Euler, dt 0.033 s) with a moving leader.
#include <catch2/catch.hpp>

#include <cmath>

#include "formbench/core/allocation_counter.hpp"
#include "formbench/control/box_shape.hpp"
#include "formbench/control/eigen_decompositions.hpp"
#include "formbench/control/lyapunov_formation_controller.hpp"
#include "formbench/core/random.hpp"

namespace formbench {
namespace {

constexpr double kDt = 0.033;

Eigen::Matrix2Xd random_points(Rng& rng, int n, double half_range) {
  Eigen::Matrix2Xd p(2, n);
  for (int i = 0; i < n; ++i) p.col(i) << rng.uniform(-half_range, half_range), rng.uniform(-half_range, half_range);
  return p;
}

LyapunovControllerConfig unclipped(bool agent_agent_edges = true, bool agent_entity_edges = false) {
  LyapunovControllerConfig config;
  config.speed_limit_m_s = 1e6;
  config.agent_agent_edges = agent_agent_edges;
  config.agent_entity_edges = agent_entity_edges;
  return config;
}

// Edge errors straight from the incidence matrices: e = (X B1 + S B2) - (Xhat B1 + Shat B2),
// S = [leader, entities].
Eigen::Matrix2Xd edge_errors(const LyapunovFormationController& controller, const Eigen::Matrix2Xd& x,
                             const Eigen::Matrix2Xd& xhat, const Eigen::Matrix2Xd& s,
                             const Eigen::Matrix2Xd& shat) {
  const int m = controller.num_agents();
  const Eigen::MatrixXd b1 = agent_incidence(controller.edges(), m);
  const Eigen::MatrixXd b2 = entity_incidence(controller.edges(), m, static_cast<int>(s.cols()));
  return (x * b1 + s * b2) - (xhat * b1 + shat * b2);
}

// Projector onto range(B1^T) (E x E), from an SVD, independent of the controller's factorisation.
Eigen::MatrixXd range_projector(const Eigen::MatrixXd& b1) {
  const LeftSingular svd = left_singular(b1.transpose());
  int rank = 0;
  for (Eigen::Index i = 0; i < svd.values.size(); ++i) rank += svd.values(i) > 1e-10 ? 1 : 0;
  const Eigen::MatrixXd u = svd.u.leftCols(rank);
  return u * u.transpose();
}

}  // namespace

TEST_CASE("least-squares velocities match the closed form for two agents and the leader", "[control][lyapunov]") {
  // Edges 0->L, 1->L, 0->1: B1^T = [1 0; 0 1; 1 -1], (B1 B1^T)^-1 B1 w in closed form.
  LyapunovFormationController controller(2, unclipped());
  REQUIRE(controller.edges().size() == 3);
  REQUIRE(controller.solver().rank() == 2);
  Rng rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix2Xd w = random_points(rng, 3, 1.0);
    Eigen::Matrix2Xd u;
    controller.solver().solve(w, u);
    const Vec2 u0 = (2.0 * w.col(0) + w.col(1) + w.col(2)) / 3.0;
    const Vec2 u1 = (w.col(0) + 2.0 * w.col(1) - w.col(2)) / 3.0;
    CHECK((u.col(0) - u0).norm() < 1e-13);
    CHECK((u.col(1) - u1).norm() < 1e-13);

    // Through the controller: w_k = -k e_k (+ v_L on the leader edges).
    const Eigen::Matrix2Xd x = random_points(rng, 2, 1.0);
    const Eigen::Matrix2Xd xhat = random_points(rng, 2, 1.0);
    const Vec2 leader(rng.uniform(-1, 1), rng.uniform(-1, 1));
    const Vec2 leader_hat(rng.uniform(-1, 1), rng.uniform(-1, 1));
    const Vec2 v(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1));
    const double k = controller.config().gain_per_s;
    const Vec2 w0 = -k * ((x.col(0) - leader) - (xhat.col(0) - leader_hat)) + v;
    const Vec2 w1 = -k * ((x.col(1) - leader) - (xhat.col(1) - leader_hat)) + v;
    const Vec2 w2 = -k * ((x.col(0) - x.col(1)) - (xhat.col(0) - xhat.col(1)));
    controller.compute(x, xhat, leader, leader_hat, v, u);
    CHECK((u.col(0) - (2.0 * w0 + w1 + w2) / 3.0).norm() < 1e-13);
    CHECK((u.col(1) - (w0 + 2.0 * w1 - w2) / 3.0).norm() < 1e-13);
  }
}

TEST_CASE("least-squares velocities satisfy the normal equations on larger graphs", "[control][lyapunov]") {
  Rng rng(12);
  for (int m = 1; m <= 6; ++m) {
    for (int extra = 0; extra <= 3; extra += 3) {
      const auto edges = build_formation_edges(m, 1 + extra, {true, true});
      const Eigen::MatrixXd b1 = agent_incidence(edges, m);
      const LeastSquaresEdgeSolver solver(b1);
      REQUIRE(solver.rank() == m);
      const Eigen::Matrix2Xd w = random_points(rng, static_cast<int>(edges.size()), 1.0);
      Eigen::Matrix2Xd u;
      solver.solve(w, u);
      // Normal equations B1 (B1^T u - w) = 0, coordinate by coordinate.
      const Eigen::Matrix2Xd residual = u * b1 - w;
      CHECK((residual * b1.transpose()).cwiseAbs().maxCoeff() < 1e-12);
    }
  }
}

TEST_CASE("rank-deficient incidence gives the minimum-norm least-squares velocities", "[control][lyapunov]") {
  // Agent-agent edges only (complete graph on n agents, no entity): B1 B1^T is the Laplacian
  // L = n I - 1 1^T with pseudo-inverse (I - 1 1^T / n) / n, and the minimum-norm solution has no
  // common drift (sum of u = 0).
  Rng rng(13);
  for (int n = 2; n <= 5; ++n) {
    std::vector<FormationEdge> edges;
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) edges.push_back({i, j});
    }
    const Eigen::MatrixXd b1 = agent_incidence(edges, n);
    const LeastSquaresEdgeSolver solver(b1);
    CHECK(solver.rank() == n - 1);
    const Eigen::MatrixXd laplacian_pinv =
        (Eigen::MatrixXd::Identity(n, n) - Eigen::MatrixXd::Constant(n, n, 1.0 / n)) / n;
    for (int trial = 0; trial < 10; ++trial) {
      const Eigen::Matrix2Xd w = random_points(rng, static_cast<int>(edges.size()), 1.0);
      Eigen::Matrix2Xd u;
      solver.solve(w, u);
      const Eigen::Matrix2Xd expected = w * b1.transpose() * laplacian_pinv;
      CHECK((u - expected).cwiseAbs().maxCoeff() < 1e-12);
      CHECK(u.rowwise().sum().norm() < 1e-12);
      CHECK(((u * b1 - w) * b1.transpose()).cwiseAbs().maxCoeff() < 1e-12);
    }
  }
}

TEST_CASE("dV/dt matches -k|Pe|^2 + e^T (I-P) B2^T ds/dt (central differences)", "[control][lyapunov]") {
  Rng rng(14);
  const int m = 4;
  const int extra = 2;
  for (bool agent_agent : {true, false}) {
    LyapunovFormationController controller(m, unclipped(agent_agent, true), extra);
    const Eigen::MatrixXd b1 = agent_incidence(controller.edges(), m);
    const Eigen::MatrixXd b2 = entity_incidence(controller.edges(), m, 1 + extra);
    const Eigen::MatrixXd p = range_projector(b1);
    const auto num_edges = static_cast<Eigen::Index>(controller.edges().size());
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::Matrix2Xd x = random_points(rng, m, 1.0);
      const Eigen::Matrix2Xd xhat = random_points(rng, m, 1.0);
      const Eigen::Matrix2Xd s = random_points(rng, 1 + extra, 1.0);
      const Eigen::Matrix2Xd shat = random_points(rng, 1 + extra, 1.0);  // not realisable
      const Eigen::Matrix2Xd sdot = random_points(rng, 1 + extra, 0.1);
      const Eigen::Matrix2Xd ents = s.rightCols(extra), ents_hat = shat.rightCols(extra),
                             ents_dot = sdot.rightCols(extra);
      Eigen::Matrix2Xd u;
      controller.compute(x, xhat, s.col(0), shat.col(0), sdot.col(0), ents, ents_hat, ents_dot, u);
      const auto value = [&](double t) {
        const Eigen::Matrix2Xd xt = x + t * u;
        const Eigen::Matrix2Xd st = s + t * sdot;
        return controller.lyapunov_value(xt, xhat, st.col(0), shat.col(0), st.rightCols(extra), ents_hat);
      };
      const double h = 1e-5;
      const double dv_fd = (value(h) - value(-h)) / (2.0 * h);
      const Eigen::Matrix2Xd e = edge_errors(controller, x, xhat, s, shat);
      REQUIRE(e.cols() == num_edges);
      const double k = controller.config().gain_per_s;
      const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(num_edges, num_edges);
      const double predicted = -k * (e * p).squaredNorm() +
                               (e.array() * ((sdot * b2) * (identity - p)).array()).sum();
      CHECK(dv_fd == Approx(predicted).epsilon(1e-7).margin(1e-9));
      // The controller's value is 1/2 |e|^2 of the incidence-matrix errors.
      CHECK(value(0.0) == Approx(0.5 * e.squaredNorm()).epsilon(1e-13));
    }
  }
}

TEST_CASE("closed loop with a constant-velocity leader: V shrinks by (1 - k dt)^2 per step", "[control][lyapunov]") {
  for (bool agent_agent : {true, false}) {
    LyapunovFormationController controller(4, unclipped(agent_agent));
    const double k = controller.config().gain_per_s;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      Rng rng(100 + seed);
      Eigen::Matrix2Xd x = random_points(rng, 4, 1.0);
      const Eigen::Matrix2Xd xhat = random_points(rng, 4, 0.5);
      Vec2 leader(rng.uniform(-1, 1), rng.uniform(-0.8, 0.8));
      const Vec2 leader_hat = leader;  // planned with the leader where it starts
      const Vec2 v(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1));
      Eigen::Matrix2Xd u(2, 4);
      const double v0 = controller.lyapunov_value(x, xhat, leader, leader_hat);
      double v_prev = v0;
      for (int step = 0; step < 300; ++step) {
        controller.compute(x, xhat, leader, leader_hat, v, u);
        x += kDt * u;
        leader += kDt * v;
        const double v_now = controller.lyapunov_value(x, xhat, leader, leader_hat);
        REQUIRE(v_now == Approx(std::pow(1.0 - k * kDt, 2) * v_prev).epsilon(1e-9).margin(1e-300));
        v_prev = v_now;
      }
      CHECK(v_prev < 1e-8 * v0);
    }
  }
}

TEST_CASE("closed loop with a time-varying leader velocity and the 0.2 m/s clip: V never grows", "[control][lyapunov]") {
  // With desired displacements taken from positions, the least-squares law is u_i = v_L - k e_iL
  // for every graph choice; the clip is a projection (firmly non-expansive), so with |v_L| <= v_max
  // and k dt <= 2 every edge error, hence V, is non-increasing (docs/notes/control.md).
  for (bool agent_agent : {true, false}) {
    LyapunovControllerConfig config;
    config.agent_agent_edges = agent_agent;
    LyapunovFormationController controller(4, config);
    LyapunovFormationController reference(4, LyapunovControllerConfig{});
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      Rng rng(200 + seed);
      Eigen::Matrix2Xd x = random_points(rng, 4, 1.2);
      const Eigen::Matrix2Xd xhat = random_points(rng, 4, 0.4);
      Vec2 leader(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5));
      const Vec2 leader_hat(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5));
      const double v0 = controller.lyapunov_value(x, xhat, leader, leader_hat);
      double v_prev = v0;
      double max_speed = 0.0;
      Eigen::Matrix2Xd u(2, 4), u_reference(2, 4);
      for (int step = 0; step < 700; ++step) {
        const double t = step * kDt;
        const Vec2 v = 0.1 * Vec2(std::cos(0.7 * t + seed), std::sin(0.4 * t));
        controller.compute(x, xhat, leader, leader_hat, v, u);
        reference.compute(x, xhat, leader, leader_hat, v, u_reference);
        REQUIRE((u - u_reference).cwiseAbs().maxCoeff() < 1e-12);
        max_speed = std::max(max_speed, u.colwise().norm().maxCoeff());
        x += kDt * u;
        leader += kDt * v;
        const double v_now = controller.lyapunov_value(x, xhat, leader, leader_hat);
        REQUIRE(v_now <= v_prev * (1.0 + 1e-12));
        v_prev = v_now;
      }
      CHECK(max_speed == Approx(0.2));  // the clip was active
      CHECK(v_prev < 1e-8 * v0);
      // Every agent sits at its planned offset from the (moved) leader.
      for (int i = 0; i < 4; ++i) {
        CHECK(((x.col(i) - leader) - (xhat.col(i) - leader_hat)).norm() < 1e-4);
      }
    }
  }
}

TEST_CASE("FS: agents converge onto the box carried by a moving leader", "[control][lyapunov]") {
  LyapunovFormationController controller(4, LyapunovControllerConfig{});
  BoxShape box(BoxShapeConfig{});
  Rng rng(31);
  Eigen::Matrix2Xd x = random_points(rng, 4, 1.0);
  Vec2 leader(0.0, 0.0);
  Eigen::Matrix2Xd u(2, 4);
  Eigen::Matrix2Xd slots(2, 4);
  double v_prev = 1e300;
  for (int step = 0; step < 600; ++step) {
    const double t = step * kDt;
    const Vec2 v = 0.1 * Vec2(std::cos(0.3 * t), std::sin(0.5 * t));
    slots = box.slots(leader);
    controller.compute(x, slots, leader, leader, v, u);
    const double v_now = controller.lyapunov_value(x, slots, leader, leader);
    REQUIRE(v_now <= v_prev * (1.0 + 1e-12));
    v_prev = v_now;
    x += kDt * u;
    leader += kDt * v;
  }
  CHECK((x - box.slots(leader)).colwise().norm().maxCoeff() < 1e-4);
}

TEST_CASE("inconsistent entity references: P e decays, (I-P) e stays, V falls to the floor", "[control][lyapunov]") {
  const int m = 3;
  const int extra = 2;
  LyapunovFormationController controller(m, unclipped(true, true), extra);
  const Eigen::MatrixXd p = range_projector(agent_incidence(controller.edges(), m));
  const double k = controller.config().gain_per_s;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Rng rng(300 + seed);
    Eigen::Matrix2Xd x = random_points(rng, m, 1.0);
    const Eigen::Matrix2Xd xhat = random_points(rng, m, 1.0);
    const Eigen::Matrix2Xd s = random_points(rng, 1 + extra, 1.0);
    Eigen::Matrix2Xd shat = s;
    shat.rightCols(extra) += random_points(rng, extra, 0.3);  // planner's stale entity positions
    const Eigen::Matrix2Xd zero = Eigen::Matrix2Xd::Zero(2, extra);
    const Eigen::Matrix2Xd e0 = edge_errors(controller, x, xhat, s, shat);
    const double controllable0 = 0.5 * (e0 * p).squaredNorm();
    const double floor = 0.5 * (e0 - e0 * p).squaredNorm();
    REQUIRE(floor > 1e-4);  // the references really are inconsistent
    Eigen::Matrix2Xd u(2, m);
    for (int step = 1; step <= 400; ++step) {
      controller.compute(x, xhat, s.col(0), shat.col(0), Vec2::Zero(), s.rightCols(extra),
                         shat.rightCols(extra), zero, u);
      x += kDt * u;
      const double v = controller.lyapunov_value(x, xhat, s.col(0), shat.col(0), s.rightCols(extra),
                                                 shat.rightCols(extra));
      REQUIRE(v == Approx(floor + controllable0 * std::pow(1.0 - k * kDt, 2 * step)).epsilon(1e-9));
    }
  }
}

TEST_CASE("Lyapunov controller compute() does not allocate", "[control][lyapunov]") {
  if (!allocation_counter_linked()) {
    WARN("allocation counting unavailable in this build (sanitizer); not checked");
    return;
  }
  {
    AllocationCounter sanity;
    std::vector<double> heap(16, 1.0);
    REQUIRE(sanity.calls() >= 1);  // the counter sees allocations
  }
  for (int m : {4, 8}) {
    LyapunovFormationController controller(m, LyapunovControllerConfig{}, 2);
    LyapunovControllerConfig with_entities;
    with_entities.agent_entity_edges = true;
    LyapunovFormationController controller_entities(m, with_entities, 2);
    Rng rng(41);
    const Eigen::Matrix2Xd x = random_points(rng, m, 1.0);
    const Eigen::Matrix2Xd xhat = random_points(rng, m, 1.0);
    const Eigen::Matrix2Xd ents = random_points(rng, 2, 1.0);
    const Eigen::Matrix2Xd ents_dot = Eigen::Matrix2Xd::Zero(2, 2);
    const Vec2 leader(0.1, 0.2), leader_hat(0.0, 0.0), v(0.05, 0.0);
    Eigen::Matrix2Xd u(2, m);
    AllocationCounter counter;
    for (int step = 0; step < 10; ++step) {
      controller.compute(x, xhat, leader, leader_hat, v, u);
      controller_entities.compute(x, xhat, leader, leader_hat, v, ents, ents, ents_dot, u);
      (void)controller.lyapunov_value(x, xhat, leader, leader_hat);
    }
    CHECK(counter.calls() == 0);
  }
}

TEST_CASE("Lyapunov controller rejects bad configuration and inputs", "[control][lyapunov]") {
  LyapunovControllerConfig config;
  config.gain_per_s = 0.0;
  CHECK_THROWS_AS(config.validate(), std::invalid_argument);
  CHECK_THROWS_AS(LyapunovFormationController(4, config), std::invalid_argument);
  config = {};
  config.speed_limit_m_s = -1.0;
  CHECK_THROWS_WITH(config.validate(), Catch::Contains("speed_limit_m_s"));
  config = {};
  config.gain_per_s = std::nan("");
  CHECK_THROWS_WITH(config.validate(), Catch::Contains("gain_per_s"));
  CHECK_THROWS_AS(LyapunovFormationController(0, LyapunovControllerConfig{}), std::invalid_argument);

  LyapunovFormationController controller(3, LyapunovControllerConfig{});
  Eigen::Matrix2Xd u;
  const Eigen::Matrix2Xd wrong = Eigen::Matrix2Xd::Zero(2, 2);
  const Eigen::Matrix2Xd right = Eigen::Matrix2Xd::Zero(2, 3);
  CHECK_THROWS_AS(controller.compute(wrong, right, Vec2::Zero(), Vec2::Zero(), Vec2::Zero(), u),
                  std::invalid_argument);
  LyapunovControllerConfig entity_config;
  entity_config.agent_entity_edges = true;
  LyapunovFormationController with_entities(3, entity_config, 2);
  CHECK_THROWS_WITH(with_entities.compute(right, right, Vec2::Zero(), Vec2::Zero(), Vec2::Zero(), u),
                    Catch::Contains("entities"));
}

TEST_CASE("the factored edge solve of a large team equals the dense pseudo-inverse product",
          "[control][lyapunov][scale]") {
  Rng rng(15);
  for (int agents : {4, 5, 8, 20, 50}) {
    for (bool agent_edges : {true, false}) {
      const auto edges = build_formation_edges(agents, 1, {agent_edges, false});
      const LeastSquaresEdgeSolver solver(agent_incidence(edges, agents));
      INFO("agents " << agents << ", agent-agent edges " << agent_edges);
      CHECK(solver.factored() == (agents >= kFactoredSolveMinAgents));
      for (int trial = 0; trial < 10; ++trial) {
        Eigen::Matrix2Xd w(2, static_cast<Eigen::Index>(edges.size()));
        for (Eigen::Index k = 0; k < w.size(); ++k) w.data()[k] = rng.uniform(-1.0, 1.0);
        Eigen::Matrix2Xd fast(2, agents), dense(2, agents);
        solver.solve(w, fast);
        solver.solve_dense(w, dense);
        CHECK((fast - dense).cwiseAbs().maxCoeff() <= 1e-12 * std::max(1.0, dense.cwiseAbs().maxCoeff()));
      }
    }
  }
}

}  // namespace formbench

