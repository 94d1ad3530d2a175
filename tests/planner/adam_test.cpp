// Adam and the formation planner, eq. (formation_planning): Adam against the closed-form
// minimiser of convex quadratics, the planner's behaviour on single-basis problems whose answer
// is known, the arena projection, warm starts, determinism, and no allocation per call.
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

// tests/planner/CMakeLists.txt compiles only the *_test.cpp files, so the allocation counter's
// definitions (malloc interposition, one copy per executable) come in through this include.
#include "formbench/core/allocation_counter.hpp"
#include "formbench/core/random.hpp"
#include "formbench/costs/true_costs.hpp"
#include "formbench/planner/formation_planner.hpp"
#include "formbench/scene/scene_generator.hpp"
#include "config_validation.hpp"
#include "paper_basis.hpp"

using namespace formbench;

namespace {

Eigen::Matrix2Xd box_around(const Vec2& centre, double half) {
  Eigen::Matrix2Xd agents(2, 4);
  agents << centre.x() - half, centre.x() + half, centre.x() + half, centre.x() - half,
            centre.y() - half, centre.y() - half, centre.y() + half, centre.y() + half;
  return agents;
}

bool bitwise_equal(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0;
}

/// Four agents about 1 m from the payload, with proximity alone: far enough that each Adam step
/// of a short planning call still lowers the surrogate.
struct FarFromPayload {
  Vec2 payload{0.5, 0.2};
  CostContext context{payload, nullptr, nullptr};
  Eigen::Matrix2Xd agents = box_around(Vec2(-0.5, -0.2), 0.25);
  Eigen::VectorXd weights = Eigen::VectorXd::Ones(1);
  /// The positions of `planner`'s next plan for these agents.
  Eigen::Matrix2Xd plan(FormationPlanner& planner) const { return planner.plan(agents, context, weights).positions; }
};

/// A planner of four agents on the proximity basis alone (its one weight: 1), whose optimum puts
/// every agent on the payload.
FormationPlanner proximity_planner(const FormationPlannerConfig& config, const Arena& arena = Arena{}) {
  return FormationPlanner(config, BasisSet({basis_spec_named("proximity")}), arena, 4);
}

}  // namespace

TEST_CASE("Adam's first step moves every coordinate by the learning rate", "[adam]") {
  AdamConfig config;
  config.learning_rate = 0.02;
  Adam adam(config);
  adam.reset(3);
  Eigen::VectorXd x(3), g(3);
  x << 1.0, -2.0, 0.5;
  g << 40.0, -1e-3, 0.0;
  const Eigen::VectorXd start = x;
  adam.step(x, g);
  // Bias correction makes m_hat = g and v_hat = g^2 at t = 1: the step is lr g / (|g| + eps).
  CHECK(x(0) == Approx(start(0) - 0.02 * 40.0 / (40.0 + 1e-8)));
  CHECK(x(1) == Approx(start(1) + 0.02 * 1e-3 / (1e-3 + 1e-8)));
  CHECK(x(2) == start(2));
  CHECK(adam.steps() == 1);
  adam.reset(3);
  CHECK(adam.steps() == 0);
}

TEST_CASE("Adam converges to the minimiser of random convex quadratics", "[adam]") {
  // f(x) = x^T Q x / 2 - b^T x with Q symmetric positive definite: x* = Q^{-1} b. With a
  // constant rate Adam hovers within about lr of x* (its steps are normalised), so we run a
  // step-decay schedule lr = 1e-2, 1e-3, 1e-4 (fresh moments each phase) and require the
  // distance to x* to fall below the phase's rate after each phase.
  Rng rng(derive_seed(7, {"planner", "adam-quadratic"}));
  double worst_final = 0.0;
  for (int trial = 0; trial < 100; ++trial) {
    const int n = 2 + static_cast<int>(rng.below(7));
    Eigen::MatrixXd root(n, n);
    for (int c = 0; c < n; ++c)
      for (int r = 0; r < n; ++r) root(r, c) = rng.normal();
    const Eigen::MatrixXd q = root * root.transpose() + 0.5 * Eigen::MatrixXd::Identity(n, n);
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i) b(i) = rng.normal();
    const Eigen::VectorXd minimiser = q.ldlt().solve(b);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n), gradient(n);
    for (double rate : {1e-2, 1e-3, 1e-4}) {
      AdamConfig config;
      config.learning_rate = rate;
      Adam adam(config);
      adam.reset(n);
      for (int k = 0; k < 5000; ++k) {
        gradient.noalias() = q * x - b;
        adam.step(x, gradient);
      }
      INFO("trial " << trial << ", n = " << n << ", rate " << rate);
      REQUIRE((x - minimiser).norm() < rate);
    }
    worst_final = std::max(worst_final, (x - minimiser).norm());
  }
  std::printf("[adam quadratic] 100 problems, n in [2, 8], lr 1e-2/1e-3/1e-4 x 5000 steps: "
              "max |x - x*| %.2e\n", worst_final);
}

TEST_CASE("Adam config validation names the YAML key and the range", "[adam]") {
  CHECK(validation_message(AdamConfig{}) == "");
  CHECK(validation_message(defaults_with(&AdamConfig::learning_rate, 0.0)) == "learning_rate must be > 0, got 0");
  CHECK(validation_message(defaults_with(&AdamConfig::beta1, 1.0)) == "beta1 must lie in [0, 1), got 1");
  CHECK(validation_message(defaults_with(&AdamConfig::beta2, -0.1)) == "beta2 must lie in [0, 1), got -0.1");
  CHECK(validation_message(defaults_with(&AdamConfig::epsilon, std::nan(""))) ==
        "epsilon must be a finite number > 0, got nan");
  CHECK(validation_message(defaults_with(&AdamConfig::tolerance_m, -1e-4)) ==
        "tolerance_m must be >= 0 (0: a fixed count), got -1e-04");
  CHECK_THAT(validation_message(defaults_with(&AdamConfig::tolerance_m, std::nan(""))),
             Catch::StartsWith("tolerance_m must be a finite number"));
  CHECK(validation_message(defaults_with(&AdamConfig::patience, 0)) == "patience must be >= 1, got 0");
  const AdamConfig config = defaults_with(&AdamConfig::iterations, 0);
  CHECK(validation_message(config) == "iterations must be >= 1, got 0");
  CHECK_THROWS_AS(Adam(config), FieldError);
  // Held by the planner's config, the key is the planner section's: adam.iterations.
  FormationPlannerConfig planner;
  planner.adam = config;
  CHECK_THROWS_WITH(planner.validate(), "adam.iterations must be >= 1, got 0");
}

TEST_CASE("Adam's step reports its largest coordinate move", "[adam]") {
  Rng rng(17);
  AdamConfig config;
  Adam adam(config);
  adam.reset(6);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(6), g(6);
  for (int t = 0; t < 50; ++t) {
    for (int i = 0; i < 6; ++i) g(i) = rng.uniform(-1.0, 1.0) + 0.3 * x(i);
    const Eigen::VectorXd before = x;
    const double move = adam.step(x, g);
    CHECK(move == Approx((x - before).cwiseAbs().maxCoeff()).epsilon(1e-12));
  }
}

TEST_CASE("a tolerance stops Adam once patience steps in a row are small", "[planner]") {
  // The proximity basis alone: a convex bowl with its minimum at the payload. A cold start 0.3 m
  // away needs about 60 steps of 5 mm, then Adam settles; the fixed count runs all 400.
  const Vec2 payload(0.2, 0.1);
  const CostContext context{payload, nullptr, nullptr};
  const Eigen::Matrix2Xd agents = box_around(payload, 0.2);
  const Eigen::VectorXd weights = Eigen::VectorXd::Ones(1);
  FormationPlannerConfig fixed;
  fixed.adam.iterations = 400;
  fixed.adam.warm_start = WarmStart::kCurrentPositions;
  FormationPlanner reference = proximity_planner(fixed);
  const FormationPlan& full = reference.plan(agents, context, weights);
  CHECK(full.iterations == 400);

  FormationPlannerConfig early = fixed;
  early.adam.tolerance_m = 2e-4;
  early.adam.patience = 3;
  FormationPlanner stopping = proximity_planner(early);
  const FormationPlan& stopped = stopping.plan(agents, context, weights);
  INFO("stopped after " << stopped.iterations << " steps");
  CHECK(stopped.iterations >= 3);
  CHECK(stopped.iterations < 400);
  // Converged: no agent is more than a few tolerances from the payload, as with the full count.
  for (Eigen::Index j = 0; j < 4; ++j) CHECK((stopped.positions.col(j) - payload).norm() < 0.005);
  CHECK(stopped.surrogate <= full.surrogate + 1e-4);

  // The stop is exactly the rule: replay the same Adam steps and find the first run of
  // `patience` moves at most the tolerance.
  Adam adam(early.adam);
  Eigen::VectorXd x(8), g(8);
  for (Eigen::Index j = 0; j < 4; ++j) x.segment<2>(2 * j) = agents.col(j);
  adam.reset(8);
  int run = 0, steps = 0;
  while (run < early.adam.patience && steps < early.adam.iterations) {
    for (Eigen::Index j = 0; j < 4; ++j) g.segment<2>(2 * j) = 2.0 * (x.segment<2>(2 * j) - payload);
    const double move = adam.step(x, g);
    ++steps;
    run = move <= early.adam.tolerance_m ? run + 1 : 0;
  }
  CHECK(stopped.iterations == steps);

  // A tolerance of 0 is the fixed count, bit for bit.
  FormationPlannerConfig zero = fixed;
  zero.adam.tolerance_m = 0.0;
  FormationPlanner same = proximity_planner(zero);
  const FormationPlan& again = same.plan(agents, context, weights);
  CHECK(again.iterations == 400);
  CHECK(bitwise_equal(again.positions, full.positions));
}

TEST_CASE("the plan carries A at the plan, and start_like gives another planner the same start",
          "[planner]") {
  const std::vector<Vec2> threats{Vec2(1.0, 0.5), Vec2(-0.8, 0.6)};
  const std::vector<Vec2> obstacles{Vec2(0.4, 0.1)};
  Eigen::VectorXd weights(5);
  weights << 0.1, 0.4, 0.2, 0.15, 0.15;
  // Every warm start and both kinds of moments: what start_like copies is all that matters.
  const auto [start, carried] =
      GENERATE(std::pair{WarmStart::kPreviousPlan, false},
               std::pair{WarmStart::kPreviousPlanShifted, false},
               std::pair{WarmStart::kPreviousPlan, true},
               std::pair{WarmStart::kPreviousPlanShifted, true});
  FormationPlannerConfig config;
  config.adam.iterations = 30;
  config.adam.warm_start = start;
  config.adam.carry_moments = carried;
  FormationPlanner first(config, BasisSet(paper_basis_specs()), Arena{}, 4);
  FormationPlanner second(config, BasisSet(paper_basis_specs()), Arena{}, 4);
  const Vec2 payload(-0.2, 0.1);
  const CostContext context{payload, &threats, &obstacles};
  const Eigen::Matrix2Xd agents = box_around(payload, 0.25);
  first.plan(agents, context, weights);  // gives `first` a previous plan
  second.start_like(first);
  const Vec2 moved_payload = payload + Vec2(0.01, 0.0);
  const CostContext moved_context{moved_payload, &threats, &obstacles};
  const Eigen::Matrix2Xd moved = box_around(moved_payload, 0.25);
  const FormationPlan& a = first.plan(moved, moved_context, weights);
  const FormationPlan& b = second.plan(moved, moved_context, weights);
  CHECK(bitwise_equal(a.positions, b.positions));
  // The gradients the plan carries are those of the basis set at the returned positions.
  BasisSet basis(paper_basis_specs());
  basis.prepare(moved, moved_context);
  Eigen::VectorXd values(5);
  Eigen::MatrixXd gradients(8, 5);
  basis.values_and_gradients(a.positions, moved_context, values, gradients);
  CHECK(bitwise_equal(gradients, a.basis_gradients));
  CHECK(bitwise_equal(values, a.basis_values));
  FormationPlanner three(config, BasisSet(paper_basis_specs()), Arena{}, 3);
  CHECK_THROWS_AS(three.start_like(first), std::invalid_argument);
}

TEST_CASE("the planner with the proximity basis moves agents to the payload", "[planner]") {
  const Vec2 payload(0.2, 0.1);
  const CostContext context{payload, nullptr, nullptr};
  const Eigen::Matrix2Xd agents = box_around(Vec2(-0.6, -0.3), 0.3);
  const Eigen::VectorXd weights = Eigen::VectorXd::Ones(1);
  SECTION("default settings: every agent gets closer") {
    FormationPlanner planner = proximity_planner(FormationPlannerConfig{});
    const FormationPlan& plan = planner.plan(agents, context, weights);
    for (Eigen::Index j = 0; j < agents.cols(); ++j) {
      CHECK((plan.positions.col(j) - payload).norm() < (agents.col(j) - payload).norm() - 0.1);
    }
  }
  SECTION("enough iterations: every agent reaches the payload") {
    FormationPlannerConfig config;
    config.adam.iterations = 1000;
    FormationPlanner planner = proximity_planner(config);
    const FormationPlan& plan = planner.plan(agents, context, weights);
    for (Eigen::Index j = 0; j < agents.cols(); ++j) {
      INFO("agent " << j << " ends " << (plan.positions.col(j) - payload).norm() << " m away");
      CHECK((plan.positions.col(j) - payload).norm() < 1e-3);
    }
    CHECK(plan.surrogate < 4e-6);
  }
}

TEST_CASE("planned positions stay inside the arena minus the margin", "[planner]") {
  FormationPlannerConfig config;
  config.arena_margin_m = 0.15;
  const Arena arena;
  SECTION("a payload outside the arena pulls the agents into the nearest corner") {
    const CostContext context{Vec2(3.0, 2.5), nullptr, nullptr};
    config.adam.iterations = 300;  // the far agent needs 0.65 m
    FormationPlanner planner = proximity_planner(config, arena);
    const Eigen::VectorXd weights = Eigen::VectorXd::Ones(1);
    const FormationPlan& plan = planner.plan(box_around(Vec2(1.0, 0.5), 0.2), context, weights);
    for (Eigen::Index j = 0; j < 4; ++j) {
      CHECK(plan.positions(0, j) == arena.x_max - 0.15);
      CHECK(plan.positions(1, j) == arena.y_max - 0.15);
    }
  }
  SECTION("random scenes, weights and start points, some outside the arena") {
    Rng rng(derive_seed(11, {"planner", "projection"}));
    FormationPlanner planner(config, BasisSet(paper_basis_specs()), arena, 4);
    std::vector<Vec2> threats(3), obstacles(3);
    for (int trial = 0; trial < 40; ++trial) {
      for (Vec2& t : threats) t = Vec2(rng.uniform(-2.0, 2.0), rng.uniform(-1.4, 1.4));
      for (Vec2& o : obstacles) o = Vec2(rng.uniform(-2.0, 2.0), rng.uniform(-1.4, 1.4));
      const Vec2 payload(rng.uniform(-1.7, 1.7), rng.uniform(-1.1, 1.1));
      Eigen::Matrix2Xd agents = box_around(payload, rng.uniform(0.1, 0.6));
      Eigen::VectorXd weights(5);
      for (int i = 0; i < 5; ++i) weights(i) = rng.uniform(0.01, 1.0);
      const FormationPlan& plan =
          planner.plan(agents, CostContext{payload, &threats, &obstacles}, weights);
      for (Eigen::Index j = 0; j < 4; ++j) {
        REQUIRE(arena.contains(plan.positions.col(j), config.arena_margin_m));
      }
    }
  }
}

TEST_CASE("the plan reports f and the surrogate at the plan, never worse than the start",
          "[planner]") {
  Rng rng(derive_seed(13, {"planner", "report"}));
  FormationPlannerConfig config;
  config.adam.warm_start = WarmStart::kCurrentPositions;
  const BasisSet reference(paper_basis_specs());
  FormationPlanner planner(config, BasisSet(paper_basis_specs()), Arena{}, 4);
  std::vector<Vec2> threats(3), obstacles(3);
  for (int trial = 0; trial < 30; ++trial) {
    for (Vec2& t : threats) t = Vec2(rng.uniform(-1.5, 1.5), rng.uniform(-0.9, 0.9));
    for (Vec2& o : obstacles) o = Vec2(rng.uniform(-1.5, 1.5), rng.uniform(-0.9, 0.9));
    const Vec2 payload(rng.uniform(-1.0, 1.0), rng.uniform(-0.5, 0.5));
    const CostContext context{payload, &threats, &obstacles};
    const Eigen::Matrix2Xd agents = box_around(payload, 0.25);
    Eigen::VectorXd weights(5);
    for (int i = 0; i < 5; ++i) weights(i) = rng.uniform(0.01, 1.0);
    weights /= weights.sum();
    Eigen::VectorXd at_start(5), at_plan(5);
    reference.values(agents, context, at_start);
    const FormationPlan& plan = planner.plan(agents, context, weights);
    reference.values(plan.positions, context, at_plan);
    CHECK(plan.basis_values == at_plan);
    CHECK(plan.surrogate == Approx(weights.dot(at_plan)).epsilon(1e-14));
    CHECK(plan.surrogate <= weights.dot(at_start));
  }
}

TEST_CASE("the planner puts an agent between a threat and the payload", "[planner]") {
  // One threat, one agent starting off to the side: protection pulls it onto the line of sight,
  // payload avoidance keeps it off the payload.
  const std::vector<Vec2> threats{Vec2(1.0, 0.3)};
  const CostContext context{Vec2(0.0, 0.0), &threats, nullptr};
  FormationPlannerConfig config;
  config.adam.iterations = 300;
  FormationPlanner planner(
      config, BasisSet({basis_spec_named("protection"), basis_spec_named("payload_avoidance")}),
      Arena{}, 1);
  Eigen::Matrix2Xd agent(2, 1);
  agent << -0.1, 0.35;
  Eigen::VectorXd weights(2);
  weights << 0.7, 0.3;
  const TrueCostConfig true_config;
  const double before = evaluate_true_costs(agent, context, true_config).at("protection_raw");
  const FormationPlan& plan = planner.plan(agent, context, weights);
  const double after = evaluate_true_costs(plan.positions, context, true_config).at("protection_raw");
  INFO("los before " << before << ", after " << after << ", plan " << plan.positions.transpose());
  CHECK(before > 0.0);
  CHECK(after < -0.95);
}

TEST_CASE("warm starts continue from the previous plan, cold starts repeat", "[planner]") {
  const FarFromPayload problem;
  FormationPlannerConfig config;
  config.adam.iterations = 20;  // 0.1 m per call: far from converged after one call
  config.adam.warm_start = WarmStart::kCurrentPositions;
  FormationPlanner cold = proximity_planner(config);
  const Eigen::Matrix2Xd cold_first = problem.plan(cold);
  const Eigen::Matrix2Xd cold_second = problem.plan(cold);
  CHECK(bitwise_equal(cold_first, cold_second));
  config.adam.warm_start = WarmStart::kPreviousPlan;
  FormationPlanner warm = proximity_planner(config);
  const Eigen::Matrix2Xd warm_first = problem.plan(warm);
  CHECK(bitwise_equal(warm_first, cold_first));
  const Eigen::Matrix2Xd warm_second = problem.plan(warm);
  for (Eigen::Index j = 0; j < 4; ++j) {
    CHECK((warm_second.col(j) - problem.payload).norm() < (cold_second.col(j) - problem.payload).norm() - 0.05);
  }
  warm.reset();
  CHECK_FALSE(warm.has_previous_plan());
  CHECK(bitwise_equal(problem.plan(warm), cold_first));
}

TEST_CASE("the shifted warm start moves the previous plan with the payload", "[planner]") {
  // A step far below anything the surrogate can change: the plan is its start point (the
  // iterate at k = 0 or within 1e-12 m of it), so the start itself can be read off.
  const std::vector<Vec2> threats{Vec2(1.0, 0.5)};
  const std::vector<Vec2> obstacles{Vec2(-0.4, 0.1)};
  Eigen::VectorXd weights(5);
  weights << 0.1, 0.4, 0.2, 0.15, 0.15;
  FormationPlannerConfig config;
  config.adam.learning_rate = 1e-12;
  config.adam.iterations = 1;
  const Vec2 payload(-0.2, 0.1), moved_payload(-0.17, 0.14);
  const Eigen::Matrix2Xd agents = box_around(payload, 0.25);
  const Eigen::Matrix2Xd elsewhere = box_around(Vec2(0.3, -0.2), 0.25);  // not the start of either
  for (const WarmStart start : {WarmStart::kPreviousPlan, WarmStart::kPreviousPlanShifted}) {
    config.adam.warm_start = start;
    FormationPlanner planner(config, BasisSet(paper_basis_specs()), Arena{}, 4);
    const Eigen::Matrix2Xd first =
        planner.plan(agents, CostContext{payload, &threats, &obstacles}, weights).positions;
    const Eigen::Matrix2Xd second =
        planner.plan(elsewhere, CostContext{moved_payload, &threats, &obstacles}, weights).positions;
    const Vec2 expected_shift = start == WarmStart::kPreviousPlan ? Vec2::Zero() : Vec2(moved_payload - payload);
    INFO(to_string(start));
    for (Eigen::Index j = 0; j < 4; ++j) CHECK((second.col(j) - first.col(j) - expected_shift).norm() < 1e-11);
  }
}

TEST_CASE("carried moments make two planning calls of k steps one call of 2k steps", "[planner]") {
  // Far from the payload, proximity's surrogate falls with every Adam step, so each call returns
  // its last iterate and the second call continues exactly where the first one stopped.
  const FarFromPayload problem;
  FormationPlannerConfig config;
  config.adam.iterations = 7;
  config.adam.carry_moments = true;
  FormationPlanner twice = proximity_planner(config);
  problem.plan(twice);
  const Eigen::Matrix2Xd two_calls = problem.plan(twice);
  config.adam.iterations = 14;
  config.adam.carry_moments = false;
  FormationPlanner once = proximity_planner(config);
  const Eigen::Matrix2Xd one_call = problem.plan(once);
  CHECK(bitwise_equal(two_calls, one_call));
  // Reset moments restart Adam: its second call's first step is again lr per coordinate.
  config.adam.iterations = 7;
  FormationPlanner restarted = proximity_planner(config);
  problem.plan(restarted);
  CHECK_FALSE(bitwise_equal(problem.plan(restarted), one_call));
}

TEST_CASE("same inputs give bit-identical plans", "[planner]") {
  const std::vector<Vec2> threats{Vec2(1.0, 0.5), Vec2(-0.8, 0.6), Vec2(0.3, -0.7)};
  const std::vector<Vec2> obstacles{Vec2(0.4, 0.1), Vec2(-0.3, -0.4)};
  Eigen::VectorXd weights(5);
  weights << 0.05, 0.5, 0.2, 0.15, 0.1;
  FormationPlannerConfig config;
  FormationPlanner first(config, BasisSet(paper_basis_specs()), Arena{}, 4);
  FormationPlanner second(config, BasisSet(paper_basis_specs()), Arena{}, 4);
  // A short moving-leader sequence with warm starts: the whole history must match.
  for (int step = 0; step < 20; ++step) {
    const Vec2 payload(-0.5 + 0.02 * step, 0.01 * step);
    const CostContext context{payload, &threats, &obstacles};
    const Eigen::Matrix2Xd agents = box_around(payload, 0.25);
    const FormationPlan& a = first.plan(agents, context, weights);
    const FormationPlan& b = second.plan(agents, context, weights);
    REQUIRE(bitwise_equal(a.positions, b.positions));
    REQUIRE(bitwise_equal(a.basis_values, b.basis_values));
    REQUIRE(std::memcmp(&a.surrogate, &b.surrogate, sizeof(double)) == 0);
  }
}

TEST_CASE("with the default settings, warm starts track a moving leader's optimum",
          "[planner]") {
  // The leader drives 5 mm per step toward a waypoint; the agents follow the plan at the
  // Robotarium's 0.2 m/s (6.6 mm per 0.033 s step). Every 10 steps the plan is compared with a
  // slow, long local refinement of it: the remaining surrogate gap shows the plan has converged.
  SceneGeneratorOptions options;
  options.seed = 3;
  const Scene scene = generate_scene(options);
  Eigen::Matrix2Xd agents(2, scene.num_agents());
  for (int j = 0; j < scene.num_agents(); ++j) agents.col(j) = scene.agents[j].head<2>();
  Vec2 payload = scene.leader.head<2>();
  const Vec2 waypoint = scene.waypoints[0];
  Eigen::VectorXd weights(5);
  weights << 0.1, 0.4, 0.2, 0.15, 0.15;
  FormationPlanner planner(FormationPlannerConfig{}, BasisSet(paper_basis_specs()), scene.arena,
                           scene.num_agents());
  FormationPlannerConfig refine_config;
  refine_config.adam.learning_rate = 0.0005;
  refine_config.adam.iterations = 3000;
  refine_config.adam.warm_start = WarmStart::kCurrentPositions;
  FormationPlanner refine(refine_config, BasisSet(paper_basis_specs()), scene.arena,
                          scene.num_agents());
  double worst_gap = 0.0;
  for (int step = 0; step < 200; ++step) {
    const Vec2 to_waypoint = waypoint - payload;
    if (to_waypoint.norm() > 0.005) payload += 0.005 * to_waypoint.normalized();
    const CostContext context = make_cost_context(scene, payload);
    const FormationPlan& plan = planner.plan(agents, context, weights);
    if (step >= 50 && step % 10 == 0) {
      const double refined = refine.plan(plan.positions, context, weights).surrogate;
      worst_gap = std::max(worst_gap, plan.surrogate - refined);
    }
    for (Eigen::Index j = 0; j < agents.cols(); ++j) {
      Vec2 move = plan.positions.col(j) - agents.col(j);
      if (move.norm() > 0.0066) move *= 0.0066 / move.norm();
      agents.col(j) += move;
    }
  }
  std::printf("[planner tracking] scene seed 3, 200 steps: worst surrogate gap to a refined plan "
              "%.2e\n", worst_gap);
  CHECK(worst_gap < 1e-3);
}

TEST_CASE("planner input errors", "[planner]") {
  FormationPlannerConfig config;
  FormationPlanner planner(config, BasisSet(paper_basis_specs()), Arena{}, 4);
  const CostContext context{Vec2(0, 0), nullptr, nullptr};
  Eigen::VectorXd weights = Eigen::VectorXd::Constant(5, 0.2);
  CHECK_THROWS_WITH(planner.plan(Eigen::Matrix2Xd::Zero(2, 3), context, weights),
                    Catch::Contains("4 agents"));
  CHECK_THROWS_WITH(planner.plan(box_around(Vec2(0, 0), 0.2), context, Eigen::VectorXd::Ones(4)),
                    Catch::Contains("5 basis functions"));
  weights(2) = -0.1;
  CHECK_THROWS_WITH(planner.plan(box_around(Vec2(0, 0), 0.2), context, weights),
                    Catch::Contains("weight 2"));
  weights(2) = std::nan("");
  CHECK_THROWS_AS(planner.plan(box_around(Vec2(0, 0), 0.2), context, weights),
                  std::invalid_argument);
  config.arena_margin_m = 1.0;  // the 2 m high arena has no room left
  CHECK_THROWS_WITH(FormationPlanner(config, BasisSet(paper_basis_specs()), Arena{}, 4),
                    Catch::Contains("arena_margin_m"));
  config = FormationPlannerConfig{};
  config.arena_margin_m = -0.1;
  CHECK_THROWS_WITH(config.validate(), Catch::Contains("arena_margin_m"));
  config = FormationPlannerConfig{};
  CHECK_THROWS_AS(FormationPlanner(config, BasisSet(paper_basis_specs()), Arena{}, 0),
                  std::invalid_argument);
}

TEST_CASE("a planning call does not allocate", "[planner][allocation]") {
  const std::vector<Vec2> threats{Vec2(1.0, 0.5), Vec2(-0.8, 0.6), Vec2(0.3, -0.7)};
  const std::vector<Vec2> obstacles{Vec2(0.4, 0.1), Vec2(-0.3, -0.4), Vec2(0.9, -0.2)};
  const Vec2 payload(0.05, -0.02);
  const CostContext context{payload, &threats, &obstacles};
  const Eigen::Matrix2Xd agents = box_around(payload, 0.25);
  Eigen::VectorXd weights = Eigen::VectorXd::Constant(5, 0.2);
  if (!allocation_counter_linked()) {
    WARN("allocation counting is off in this build (sanitizer)");
    return;
  }
  const AllocationCounter construction;
  FormationPlanner planner(FormationPlannerConfig{}, BasisSet(paper_basis_specs()), Arena{}, 4);
  REQUIRE(construction.calls() > 0);  // the counter does see the buffers being made
  const AllocationCounter counter;
  const auto start = std::chrono::steady_clock::now();
  const int calls = 50;
  double checksum = 0.0;
  for (int call = 0; call < calls; ++call) {
    checksum += planner.plan(agents, context, weights).surrogate;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::size_t allocations = counter.calls();
  std::printf("[planner timing] 4 agents, 3 threats, 3 obstacles, 5 bases, %d Adam iterations: "
              "%.1f us per planning call\n",
              planner.config().adam.iterations, 1e6 * seconds / calls);
  CHECK(allocations == 0);
  CHECK(std::isfinite(checksum));
}
