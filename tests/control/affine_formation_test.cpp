// Affine formation controller on the 5-robot box: exact follower targets, rigid motion as an
// equilibrium, closed loop with a Robotarium-style waypoint leader (single integrators, Euler,
// dt 0.033 s) against the e^{-k_p t} decay and the table of docs/design/affine_formation.md §7.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "formbench/core/allocation_counter.hpp"
#include "formbench/control/affine_formation_controller.hpp"
#include "formbench/control/box_shape.hpp"
#include "formbench/control/formation_shape.hpp"
#include "formbench/control/stress_check.hpp"
#include "formbench/control/stress_matrix.hpp"
#include "formbench/core/random.hpp"
#include "config_validation.hpp"

namespace formbench {
namespace {

constexpr double kAffineDt = 0.033;

Eigen::Matrix2Xd affine_box_nominal() {
  BoxShapeConfig config;
  config.half_length_m = 0.3;
  config.half_width_m = 0.25;
  return box_nominal_configuration(config);
}

// The Robotarium-style leader of that section 7: SI position controller, gain 1, |v| <= 0.1 m/s,
// cycling through (+-1, +-0.8) and switching when within 0.05 m.
class SquareRouteLeader {
 public:
  Vec2 position{0.0, 0.0};
  Vec2 velocity() const {
    Vec2 v = waypoints_[index_] - position;
    if (v.norm() > 0.1) v *= 0.1 / v.norm();
    return v;
  }
  void step(double dt) {
    position += dt * velocity();
    if ((waypoints_[index_] - position).norm() < 0.05) index_ = (index_ + 1) % 4;
  }

 private:
  Vec2 waypoints_[4] = {Vec2(1.0, 0.8), Vec2(-1.0, 0.8), Vec2(-1.0, -0.8), Vec2(1.0, -0.8)};
  int index_ = 0;
};

Eigen::Matrix2Xd perturbed_slots(const Eigen::Matrix2Xd& nominal, const Vec2& leader, Rng& rng, double spread) {
  Eigen::Matrix2Xd agents(2, nominal.cols() - 1);
  for (Eigen::Index i = 0; i < agents.cols(); ++i) {
    agents.col(i) = leader + nominal.col(i + 1) - nominal.col(0) +
                    Vec2(rng.uniform(-spread, spread), rng.uniform(-spread, spread));
  }
  return agents;
}

}  // namespace

TEST_CASE("AF box: leaders {L, FL, FR}, followers RR = 2 p_L - p_FL and RL = 2 p_L - p_FR", "[control][affine]") {
  const Eigen::Matrix2Xd r = affine_box_nominal();
  AffineFormationController controller(r, UndirectedGraph::complete(5), AffineFormationConfig{});
  CHECK(controller.leaders() == std::vector<int>{0, 1, 2});
  CHECK(controller.followers() == std::vector<int>{3, 4});
  CHECK((controller.stress() - complete_graph_stress(r)).cwiseAbs().maxCoeff() < 1e-12);
  Eigen::MatrixXd expected(2, 3);
  expected << 2.0, -1.0, 0.0, 2.0, 0.0, -1.0;
  CHECK((controller.follower_map() - expected).cwiseAbs().maxCoeff() < 1e-13);
  Rng rng(51);
  for (int trial = 0; trial < 10; ++trial) {
    const Vec2 leader(rng.uniform(-1, 1), rng.uniform(-1, 1));
    const Eigen::Matrix2Xd agents = perturbed_slots(r, leader, rng, 0.3);
    const double rr = (Vec2(agents.col(2)) - (2.0 * leader - agents.col(0))).norm();
    const double rl = (Vec2(agents.col(3)) - (2.0 * leader - agents.col(1))).norm();
    CHECK(controller.affine_error(agents, leader) == Approx(std::max(rr, rl)).epsilon(1e-12));
  }
}

TEST_CASE("AF: a rigidly moving nominal box is an equilibrium (u = rigid-body velocity)", "[control][affine]") {
  const Eigen::Matrix2Xd r = affine_box_nominal();
  Rng rng(52);
  for (AffineLeaderFrame frame : {AffineLeaderFrame::kWorldFixed, AffineLeaderFrame::kLeaderHeading}) {
    AffineFormationConfig config;
    config.leader_frame = frame;
    config.speed_limit_m_s = 1e6;
    AffineFormationController controller(r, UndirectedGraph::complete(5), config);
    for (int trial = 0; trial < 10; ++trial) {
      const Vec2 leader(rng.uniform(-1, 1), rng.uniform(-1, 1));
      const Vec2 v(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1));
      const double heading = rng.uniform(-3, 3);
      const double rate = rng.uniform(-0.5, 0.5);
      const bool rotating = frame == AffineLeaderFrame::kLeaderHeading;
      const Eigen::Matrix2d a = rotating ? Eigen::Rotation2Dd(heading).toRotationMatrix() : Eigen::Matrix2d::Identity();
      Eigen::Matrix2Xd agents(2, 4);
      for (int i = 0; i < 4; ++i) agents.col(i) = leader + a * r.col(i + 1);
      Eigen::Matrix2Xd u;
      controller.compute(agents, leader, v, heading, rate, u);
      for (int i = 0; i < 4; ++i) {
        // Rigid motion: v + omega x (p_i - p_L), omega = heading rate when the box turns.
        const Vec2 offset = agents.col(i) - leader;
        const Vec2 expected = v + (rotating ? rate : 0.0) * Vec2(-offset.y(), offset.x());
        CHECK((u.col(i) - expected).norm() < 1e-13);
      }
    }
  }
}

TEST_CASE("AF closed loop without clip: formation error decays exactly as (1 - k_p dt)^n", "[control][affine]") {
  const Eigen::Matrix2Xd r = affine_box_nominal();
  for (double gain : {1.0, 2.0}) {
    AffineFormationConfig config;
    config.follower_gain_per_s = gain;
    config.leader_gain_per_s = 1.0;
    config.speed_limit_m_s = 1e6;
    AffineFormationController controller(r, UndirectedGraph::complete(5), config);
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      Rng rng(600 + seed);
      SquareRouteLeader leader;
      Eigen::Matrix2Xd agents = perturbed_slots(r, leader.position, rng, 0.3);
      Eigen::Matrix2Xd u(2, 4);
      const double e0 = controller.affine_error(agents, leader.position);
      const double s0 = (agents.leftCols(2) - (r.middleCols(1, 2).colwise() + leader.position)).colwise().norm().maxCoeff();
      for (int step = 1; step <= 600; ++step) {
        const Vec2 v = leader.velocity();
        controller.compute(agents, leader.position, v, 0.0, 0.0, u);
        agents += kAffineDt * u;
        leader.step(kAffineDt);
        REQUIRE(controller.affine_error(agents, leader.position) ==
                Approx(e0 * std::pow(1.0 - gain * kAffineDt, step)).epsilon(1e-6).margin(1e-13));
        // Informed leaders: their slot error decays as (1 - k_l dt)^n.
        const double slot = (agents.leftCols(2) - (r.middleCols(1, 2).colwise() + leader.position)).colwise().norm().maxCoeff();
        REQUIRE(slot == Approx(s0 * std::pow(1.0 - kAffineDt, step)).epsilon(1e-6).margin(1e-13));
      }
    }
  }
}

TEST_CASE("AF closed loop with the 0.2 m/s clip follows the note's e^{-k_p t} table", "[control][affine]") {
  // docs/design/affine_formation.md §7, row "(20), exact, |u| <= 0.2": e_aff 0.27, 3.6e-2,
  // 4.7e-3, 2.2e-4 at 1, 3, 5, 8 s (corners up to 0.3 m off); max e_slot after 15 s 1.4e-7.
  // While the clip is active the decay is slower; once it is not, e_aff falls as e^{-k_p t}.
  const Eigen::Matrix2Xd r = affine_box_nominal();
  AffineFormationController controller(r, UndirectedGraph::complete(5), AffineFormationConfig{});
  const std::array<double, 4> marks{1.0, 3.0, 5.0, 8.0};
  const std::array<double, 4> note{0.27, 3.6e-2, 4.7e-3, 2.2e-4};
  std::ostringstream table;
  table << std::scientific << std::setprecision(2);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Rng rng(700 + seed);
    SquareRouteLeader leader;
    Eigen::Matrix2Xd agents = perturbed_slots(r, leader.position, rng, 0.3);
    Eigen::Matrix2Xd u(2, 4);
    table << "seed " << seed << ": e0 " << controller.affine_error(agents, leader.position);
    std::array<double, 4> e_at{};
    double max_speed = 0.0;
    double late_slot_error = 0.0;
    const int steps = static_cast<int>(std::lround(25.0 / kAffineDt));
    for (int step = 1; step <= steps; ++step) {
      controller.compute(agents, leader.position, leader.velocity(), 0.0, 0.0, u);
      max_speed = std::max(max_speed, u.colwise().norm().maxCoeff());
      agents += kAffineDt * u;
      leader.step(kAffineDt);
      const double t = step * kAffineDt;
      for (std::size_t m = 0; m < marks.size(); ++m) {
        if (std::abs(t - marks[m]) < kAffineDt / 2) e_at[m] = controller.affine_error(agents, leader.position);
      }
      if (t >= 15.0) late_slot_error = std::max(late_slot_error, controller.slot_error(agents, leader.position, 0.0));
    }
    for (std::size_t m = 0; m < marks.size(); ++m) {
      table << "  e_aff(" << marks[m] << " s) " << e_at[m];
      CHECK(e_at[m] > 0.1 * note[m]);  // the note's order of magnitude
      CHECK(e_at[m] < 10.0 * note[m]);
    }
    table << "  max e_slot(t >= 15 s) " << late_slot_error << "\n";
    // After the saturated start: e_aff(5)/e_aff(3) ~ e^-2 and e_aff(8)/e_aff(3) ~ e^-5.
    CHECK(e_at[2] / e_at[1] == Approx(std::exp(-2.0)).epsilon(0.2));
    CHECK(e_at[3] / e_at[1] == Approx(std::exp(-5.0)).epsilon(0.2));
    CHECK(max_speed == Approx(0.2));  // the clip was active
    CHECK(late_slot_error < 1e-5);
  }
  if (std::getenv("FORMBENCH_VERBOSE") != nullptr) std::cout << table.str();
}

TEST_CASE("AF with A = R(psi_L): the box turns with a leader on a circle", "[control][affine]") {
  const Eigen::Matrix2Xd r = affine_box_nominal();
  AffineFormationConfig config;
  config.leader_frame = AffineLeaderFrame::kLeaderHeading;
  AffineFormationController controller(r, UndirectedGraph::complete(5), config);
  const double radius = 0.5, omega = 0.2;  // 0.1 m/s
  const auto leader_at = [&](double t) { return Vec2(radius * std::cos(omega * t), radius * std::sin(omega * t)); };
  Rng rng(81);
  Eigen::Matrix2Xd agents = perturbed_slots(r, leader_at(0.0), rng, 0.3);
  Eigen::Matrix2Xd u(2, 4);
  const double e_start = controller.slot_error(agents, leader_at(0.0), std::numbers::pi / 2);
  double late = 0.0;
  for (int step = 0; step < 700; ++step) {
    const double t = step * kAffineDt;
    const Vec2 v = radius * omega * Vec2(-std::sin(omega * t), std::cos(omega * t));
    const double heading = omega * t + std::numbers::pi / 2;
    controller.compute(agents, leader_at(t), v, heading, omega, u);
    agents += kAffineDt * u;
    const double t_next = (step + 1) * kAffineDt;
    if (t_next >= 15.0) {
      late = std::max(late, controller.slot_error(agents, leader_at(t_next), omega * t_next + std::numbers::pi / 2));
    }
  }
  CHECK(e_start > 0.1);
  // Euler along a turning slot leaves an O(dt) residual, here well below a millimetre.
  CHECK(late < 1e-3);
}

TEST_CASE("AF generalises: a hexagon around the leader with two informed leaders", "[control][affine]") {
  Eigen::Matrix2Xd r(2, 7);
  r.col(0).setZero();
  for (int i = 0; i < 6; ++i) r.col(i + 1) = 0.4 * Vec2(std::cos(i * std::numbers::pi / 3), std::sin(i * std::numbers::pi / 3));
  AffineFormationConfig config;
  config.speed_limit_m_s = 1e6;
  AffineFormationController controller(r, UndirectedGraph::complete(7), config);
  CHECK(controller.followers().size() == 4);
  Rng rng(82);
  SquareRouteLeader leader;
  Eigen::Matrix2Xd agents = perturbed_slots(r, leader.position, rng, 0.2);
  Eigen::Matrix2Xd u(2, 6);
  const double e0 = controller.affine_error(agents, leader.position);
  for (int step = 1; step <= 300; ++step) {
    controller.compute(agents, leader.position, leader.velocity(), 0.0, 0.0, u);
    agents += kAffineDt * u;
    leader.step(kAffineDt);
    REQUIRE(controller.affine_error(agents, leader.position) ==
            Approx(e0 * std::pow(1.0 - kAffineDt, step)).epsilon(1e-6).margin(1e-13));
  }
}

TEST_CASE("AF rejects invalid designs with the failing check named", "[control][affine]") {
  const Eigen::Matrix2Xd r = affine_box_nominal();
  CHECK_THROWS_WITH(AffineFormationController(r, UndirectedGraph::box_wheel(), AffineFormationConfig{}),
                    Catch::Contains("'psd_rank' failed"));
  AffineFormationConfig opposite;
  opposite.informed_leaders = {1, 3};  // FL and RR: collinear with L
  CHECK_THROWS_WITH(AffineFormationController(r, UndirectedGraph::complete(5), opposite),
                    Catch::Contains("'leaders_span' failed"));
  using Leaders = std::vector<int>;
  CHECK_THAT(validation_message(defaults_with(&AffineFormationConfig::informed_leaders, Leaders{0, 1})),
             Catch::Contains("informed_leaders"));
  CHECK_THROWS_WITH(AffineFormationController(r, UndirectedGraph::complete(5),
                                              defaults_with(&AffineFormationConfig::informed_leaders, Leaders{1, 7})),
                    Catch::Contains("outside"));
  CHECK_THAT(validation_message(defaults_with(&AffineFormationConfig::follower_gain_per_s, 0.0)),
             Catch::Contains("follower_gain_per_s"));
  CHECK_THAT(validation_message(defaults_with(&AffineFormationConfig::leader_gain_per_s, -1.0)),
             Catch::Contains("leader_gain_per_s"));
  CHECK_THAT(validation_message(defaults_with(&AffineFormationConfig::speed_limit_m_s, 0.0)),
             Catch::Contains("speed_limit_m_s"));
  CHECK_THROWS_AS(AffineFormationController(r, UndirectedGraph::complete(4), AffineFormationConfig{}),
                  std::invalid_argument);
  CHECK(enum_names<AffineLeaderFrame>() == std::vector<std::string>{"world_fixed", "leader_heading"});
  // The spokes + diagonals graph is valid and gives the same targets.
  UndirectedGraph sparse(5);
  for (int c = 1; c <= 4; ++c) sparse.add_edge(0, c);
  sparse.add_edge(1, 3);
  sparse.add_edge(2, 4);
  AffineFormationController sparse_controller(r, sparse, AffineFormationConfig{});
  Eigen::MatrixXd expected(2, 3);
  expected << 2.0, -1.0, 0.0, 2.0, 0.0, -1.0;
  CHECK((sparse_controller.follower_map() - expected).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("AF compute() does not allocate", "[control][affine]") {
  if (!allocation_counter_linked()) {
    WARN("allocation counting unavailable in this build (sanitizer); not checked");
    return;
  }
  AffineFormationConfig config;
  config.leader_frame = AffineLeaderFrame::kLeaderHeading;
  AffineFormationController controller(affine_box_nominal(), UndirectedGraph::complete(5), config);
  Rng rng(91);
  const Eigen::Matrix2Xd agents = perturbed_slots(affine_box_nominal(), Vec2::Zero(), rng, 0.3);
  Eigen::Matrix2Xd u(2, 4);
  AllocationCounter counter;
  for (int step = 0; step < 10; ++step) {
    controller.compute(agents, Vec2(0.1, 0.0), Vec2(0.05, 0.02), 0.3, 0.1, u);
    (void)controller.affine_error(agents, Vec2(0.1, 0.0));
    (void)controller.slot_error(agents, Vec2(0.1, 0.0), 0.3);
  }
  CHECK(counter.calls() == 0);
}

TEST_CASE("AF on a grid or ring of any team: the section 4.3 checks pass and followers reach the affine image",
          "[control][affine][scale]") {
  Rng rng(15);
  for (const ShapeKind kind : {ShapeKind::kGrid, ShapeKind::kRing}) {
    for (int agents : {2, 3, 8, 20, 50}) {
      FormationShapeConfig shape;
      shape.kind = kind;
      const Eigen::Matrix2Xd r = shape_nominal_configuration(shape, BoxShapeConfig{}, agents);
      INFO(to_string(kind) << ", " << agents << " agents");
      if (kind == ShapeKind::kRing && agents == 2) {
        // Two ring slots are opposite, collinear with L: the team does not span the plane.
        CHECK_THROWS_WITH(AffineFormationController(r, UndirectedGraph::complete(3), AffineFormationConfig{}),
                          Catch::Contains("nominal_spans"));
        continue;
      }
      const AffineFormationController c(r, UndirectedGraph::complete(agents + 1), AffineFormationConfig{});
      CHECK(check_stress_matrix(c.stress(), r, UndirectedGraph::complete(agents + 1), c.leaders()).ok());
      CHECK(static_cast<int>(c.followers().size()) == agents - 2);
      // For random affine maps q = A r + b the followers' targets G q_l are their own images.
      for (int trial = 0; trial < 5; ++trial) {
        Eigen::Matrix2d a;
        a << rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2);
        const Vec2 b(rng.uniform(-1, 1), rng.uniform(-1, 1));
        const Eigen::Matrix2Xd q = (a * r).colwise() + b;
        for (std::size_t f = 0; f < c.followers().size(); ++f) {
          Vec2 target = Vec2::Zero();
          for (std::size_t l = 0; l < c.leaders().size(); ++l)
            target += c.follower_map()(static_cast<Eigen::Index>(f), static_cast<Eigen::Index>(l)) * q.col(c.leaders()[l]);
          CHECK((target - q.col(c.followers()[f])).norm() < 1e-9 * std::max(1.0, q.cwiseAbs().maxCoeff()));
        }
      }
    }
  }
  // One agent: the leader and it cannot span the plane (Zhao A1).
  CHECK_THROWS_WITH(design_stress_matrix(Eigen::Matrix2Xd::Random(2, 2), UndirectedGraph::complete(2)),
                    Catch::Contains("nominal_spans"));
}

TEST_CASE("AF's box design is the same matrix through the shape path", "[control][affine][scale]") {
  const BoxShapeConfig box;
  const Eigen::Matrix2Xd through_shape = shape_nominal_configuration(FormationShapeConfig{}, box, 4);
  CHECK((through_shape - Eigen::Matrix2Xd(box_nominal_configuration(box))).cwiseAbs().maxCoeff() == 0.0);
  CHECK((design_stress_matrix(through_shape, UndirectedGraph::complete(5)) -
         design_stress_matrix(box_nominal_configuration(box), UndirectedGraph::complete(5)))
            .cwiseAbs()
            .maxCoeff() == 0.0);
  CHECK_THROWS_WITH(shape_offsets(FormationShapeConfig{}, box, 5), Catch::Contains("exactly 4 agents"));
}

}  // namespace formbench
