// True costs, eqs. (protection_cost), (obstacle_cost), (violation_cost): hand-computed cases,
// the normalisation, the floor and crossing count, the registry, and no allocation per call.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <string>

#include "formbench/core/allocation_counter.hpp"
#include "formbench/core/fields.hpp"
#include "formbench/core/random.hpp"
#include "formbench/costs/true_costs.hpp"
#include "config_validation.hpp"
#include "field_round_trip.hpp"

using namespace formbench;

namespace {

Eigen::Matrix2Xd agents_at(std::initializer_list<Vec2> points) {
  Eigen::Matrix2Xd agents(2, static_cast<Eigen::Index>(points.size()));
  Eigen::Index j = 0;
  for (const Vec2& p : points) agents.col(j++) = p;
  return agents;
}

}  // namespace

TEST_CASE("an agent exactly between threat and payload covers it: los = -1", "[true_costs]") {
  const std::vector<Vec2> threats{Vec2(1.0, 0.0)};
  const std::vector<Vec2> obstacles;
  const CostContext context{Vec2(0.0, 0.0), &threats, &obstacles};
  const TrueCostValues values =
      evaluate_true_costs(agents_at({Vec2(0.4, 0.0)}), context, TrueCostConfig{});
  CHECK(values.at("protection_raw") == Approx(-1.0));
  CHECK(values.at("protection") == Approx(0.0).margin(1e-15));
  CHECK(values.at("violation") == 0.0);  // -1 <= tau_p: covered
  CHECK(values.at("obstacle") == 0.0);
}

TEST_CASE("an agent behind the payload leaves the threat uncovered: los = +1", "[true_costs]") {
  const std::vector<Vec2> threats{Vec2(1.0, 0.0)};
  const CostContext context{Vec2(0.0, 0.0), &threats, nullptr};
  const TrueCostValues values =
      evaluate_true_costs(agents_at({Vec2(-0.5, 0.0)}), context, TrueCostConfig{});
  CHECK(values.at("protection_raw") == Approx(1.0));
  CHECK(values.at("protection") == Approx(1.0));
  CHECK(values.at("violation") == 1.0);
}

TEST_CASE("protection takes the best agent per threat and sums over threats", "[true_costs]") {
  // Payload at the origin; threat A at (1, 0), threat B at (0, 1).
  // Agent 1 at (0, -1): to A (1, 1), to payload (0, 1): cos = 1/sqrt(2); to B (0, 2) vs (0, 1): 1.
  // Agent 2 at (0.5, 0.5): to A (0.5, -0.5), to payload (-0.5, -0.5): cos = 0;
  //                         to B (-0.5, 0.5) vs (-0.5, -0.5): cos = 0.
  // min for A = 0 (agent 2), min for B = 0 (agent 2): c1 = 0, normalised (0 + 2) / 4 = 0.5.
  const std::vector<Vec2> threats{Vec2(1, 0), Vec2(0, 1)};
  const CostContext context{Vec2(0, 0), &threats, nullptr};
  TrueCostValues values =
      evaluate_true_costs(agents_at({Vec2(0, -1), Vec2(0.5, 0.5)}), context, TrueCostConfig{});
  CHECK(values.at("protection_raw") == Approx(0.0).margin(1e-15));
  CHECK(values.at("protection") == Approx(0.5));
  CHECK(values.at("violation") == 2.0);  // both minima (0) exceed tau_p = -0.5
  // Without agent 2, A's best is 1/sqrt(2) and B's is 1.
  values = evaluate_true_costs(agents_at({Vec2(0, -1)}), context, TrueCostConfig{});
  CHECK(values.at("protection_raw") == Approx(std::sqrt(0.5) + 1.0));
  CHECK(values.at("protection") == Approx((std::sqrt(0.5) + 1.0 + 2.0) / 4.0));
}

TEST_CASE("protection normalisation edge cases", "[true_costs]") {
  const std::vector<Vec2> none;
  const std::vector<Vec2> threats{Vec2(1, 0), Vec2(-1, 0), Vec2(0, 1)};
  SECTION("no threats gives 0") {
    const CostContext context{Vec2(0, 0), &none, &none};
    const TrueCostValues values =
        evaluate_true_costs(agents_at({Vec2(0.3, 0.2)}), context, TrueCostConfig{});
    CHECK(values.at("protection") == 0.0);
    CHECK(values.at("protection_raw") == 0.0);
    CHECK(values.at("violation") == 0.0);
  }
  SECTION("no agents covers nothing") {
    const CostContext context{Vec2(0, 0), &threats, &none};
    const TrueCostValues values =
        evaluate_true_costs(Eigen::Matrix2Xd(2, 0), context, TrueCostConfig{});
    CHECK(values.at("protection_raw") == 3.0);
    CHECK(values.at("protection") == 1.0);
    CHECK(values.at("violation") == 3.0);
  }
  SECTION("random configurations stay in [0, 1] and match (c1 + T) / 2T") {
    Rng rng(77);
    for (int trial = 0; trial < 200; ++trial) {
      Eigen::Matrix2Xd agents(2, 4);
      for (Eigen::Index j = 0; j < agents.cols(); ++j) {
        agents(0, j) = rng.uniform(-1.6, 1.6);
        agents(1, j) = rng.uniform(-1.0, 1.0);
      }
      const CostContext context{Vec2(rng.uniform(-1, 1), 0.0), &threats, &none};
      const TrueCostValues values = evaluate_true_costs(agents, context, TrueCostConfig{});
      REQUIRE(values.at("protection") >= 0.0);
      REQUIRE(values.at("protection") <= 1.0);
      REQUIRE(values.at("protection") == Approx((values.at("protection_raw") + 3.0) / 6.0));
    }
  }
}

TEST_CASE("protection_normalisation sum_over_threats is T times mean_over_threats", "[true_costs]") {
  const std::vector<Vec2> none;
  const std::vector<Vec2> threats{Vec2(1, 0), Vec2(-1, 0.4), Vec2(0.2, 1), Vec2(-0.3, -0.9)};
  TrueCostConfig sum;
  sum.protection_normalisation = ProtectionNormalisation::kSumOverThreats;
  Rng rng(78);
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::Matrix2Xd agents(2, 4);
    for (Eigen::Index j = 0; j < agents.cols(); ++j) agents.col(j) = Vec2(rng.uniform(-1.6, 1.6), rng.uniform(-1, 1));
    const CostContext context{Vec2(rng.uniform(-1, 1), 0.0), &threats, &none};
    const TrueCostValues mean_values = evaluate_true_costs(agents, context, TrueCostConfig{});
    const TrueCostValues sum_values = evaluate_true_costs(agents, context, sum);
    REQUIRE(sum_values.at("protection") == Approx((sum_values.at("protection_raw") + 4.0) / 2.0));
    REQUIRE(sum_values.at("protection") == Approx(4.0 * mean_values.at("protection")));
    REQUIRE(sum_values.at("protection") >= 0.0);
    REQUIRE(sum_values.at("protection") <= 4.0);
    // Only the reported protection moves: c1, the violation count and the obstacle sums do not.
    for (const char* name : {"protection_raw", "violation", "obstacle"})
      REQUIRE(sum_values.at(name) == mean_values.at(name));
  }
  // No threats: 0 under either normalisation.
  const CostContext empty{Vec2(0, 0), &none, &none};
  CHECK(evaluate_true_costs(agents_at({Vec2(0.3, 0.2)}), empty, sum).at("protection") == 0.0);
}

TEST_CASE("protection_normalisation is read by its YAML names and written with its default", "[true_costs]") {
  TrueCostConfig config;
  // Absent: the default applies, and the resolved config (what an experiment's digest is made of)
  // says which it was.
  const nlohmann::json absent = read_and_write_fields("tau_p: -0.5", "parameters.yaml", config);
  CHECK(absent["protection_normalisation"] == "mean_over_threats");
  CHECK(absent["obstacle_radius_m"] == 0.5);
  CHECK(config.protection_normalisation == ProtectionNormalisation::kMeanOverThreats);
  CHECK(read_and_write_fields("protection_normalisation: sum_over_threats", "parameters.yaml",
                              config)["protection_normalisation"] == "sum_over_threats");
  CHECK(config.protection_normalisation == ProtectionNormalisation::kSumOverThreats);
  CHECK_THROWS_WITH(read_and_write_fields("protection_normalisation: sum", "parameters.yaml", config),
                    Catch::Contains("protection_normalisation") && Catch::Contains("sum_over_threats"));
}

TEST_CASE("an agent on the payload or on a threat contributes los = 0", "[true_costs]") {
  const std::vector<Vec2> threats{Vec2(1, 0)};
  const CostContext context{Vec2(0, 0), &threats, nullptr};
  CHECK(evaluate_true_costs(agents_at({Vec2(0, 0)}), context, {}).at("protection_raw") == 0.0);
  CHECK(evaluate_true_costs(agents_at({Vec2(1, 0)}), context, {}).at("protection_raw") == 0.0);
}

TEST_CASE("obstacle cost sums inverse distances with a floor and counts crossings",
          "[true_costs]") {
  const std::vector<Vec2> obstacles{Vec2(0, 0), Vec2(1, 0)};
  const CostContext context{Vec2(5, 5), nullptr, &obstacles};
  TrueCostConfig config;
  // Agent at (0.5, 0): 1/0.5 + 1/0.5 = 4. Agent at (1.01, 0): 1/1.01 + 1/max(0.01, 0.055).
  const TrueCostValues values =
      evaluate_true_costs(agents_at({Vec2(0.5, 0), Vec2(1.01, 0)}), context, config);
  CHECK(values.at("obstacle") == Approx(4.0 + 1.0 / 1.01 + 1.0 / 0.055));
  CHECK(values.terms.obstacle_crossings == 1);
  // tau_o = 0.2: only the (1.01, 0)-(1, 0) pair is closer.
  CHECK(values.at("violation") == 1.0);
  config.obstacle_distance_floor_m = 0.005;
  const TrueCostValues finer =
      evaluate_true_costs(agents_at({Vec2(0.5, 0), Vec2(1.01, 0)}), context, config);
  CHECK(finer.at("obstacle") == Approx(4.0 + 1.0 / 1.01 + 1.0 / 0.01));
  CHECK(finer.terms.obstacle_crossings == 0);
}

TEST_CASE("obstacle readings: within_radius drops far pairs continuously, nearest keeps one per agent",
          "[true_costs]") {
  const std::vector<Vec2> obstacles{Vec2(0, 0), Vec2(1, 0)};
  const CostContext context{Vec2(5, 5), nullptr, &obstacles};
  // Agent A at (0.2, 0): distances 0.2 and 0.8. Agent B at (1.0, 0.02): distances ~1.0002, 0.02.
  const Eigen::Matrix2Xd agents = agents_at({Vec2(0.2, 0), Vec2(1.0, 0.02)});
  const double b_far = std::hypot(1.0, 0.02);
  TrueCostConfig config;
  config.obstacle_radius_m = 0.5;  // only (A, o1) and (B, o2) are closer than r
  const TrueCostValues values = evaluate_true_costs(agents, context, config);
  CHECK(values.at("obstacle") == Approx(1 / 0.2 + 1 / 0.8 + 1 / b_far + 1 / 0.055));
  CHECK(values.at("obstacle_within_radius") == Approx((1 / 0.2 - 2.0) + (1 / 0.055 - 2.0)));
  CHECK(values.at("obstacle_nearest") == Approx(1 / 0.2 + 1 / 0.055));
  // Continuous at r: a pair at r - 1e-9 adds almost nothing, beyond r exactly nothing.
  const Eigen::Matrix2Xd near_r = agents_at({Vec2(0.5 - 1e-9, 0)});
  CHECK(evaluate_true_costs(near_r, context, config).at("obstacle_within_radius") ==
        Approx(0.0).margin(1e-7));
  CHECK(evaluate_true_costs(agents_at({Vec2(0.5, 3)}), context, config).at("obstacle_within_radius") == 0.0);
  // r decides which pairs count.
  config.obstacle_radius_m = 0.9;
  CHECK(evaluate_true_costs(agents, context, config).at("obstacle_within_radius") ==
        Approx((1 / 0.2 - 1 / 0.9) + (1 / 0.8 - 1 / 0.9) + (1 / 0.055 - 1 / 0.9)));
  // No obstacles: every reading gives 0.
  const CostContext empty{Vec2(5, 5), nullptr, nullptr};
  const TrueCostValues none = evaluate_true_costs(agents, empty, config);
  for (const char* name : {"obstacle", "obstacle_within_radius", "obstacle_nearest"}) CHECK(none.at(name) == 0.0);
}

TEST_CASE("obstacle_radius_m must be a finite distance > 0", "[true_costs]") {
  TrueCostConfig config;
  config.obstacle_radius_m = 0.0;
  CHECK_THROWS_WITH(config.validate(), Catch::Contains("obstacle_radius_m"));
  config.obstacle_radius_m = std::nan("");
  CHECK_THROWS(config.validate());
  // A radius inside the floor is allowed (every term is then 0): older configs stay valid.
  config.obstacle_radius_m = 0.05;
  CHECK_NOTHROW(config.validate());
}

TEST_CASE("violation uses strict inequalities and configurable thresholds", "[true_costs]") {
  // Agent at (0, -1), threat (1, 0), payload origin: min los = 1/sqrt(2) ~ 0.707.
  const std::vector<Vec2> threats{Vec2(1, 0)};
  const std::vector<Vec2> obstacles{Vec2(0, -1.3)};
  const CostContext context{Vec2(0, 0), &threats, &obstacles};
  const Eigen::Matrix2Xd agents = agents_at({Vec2(0, -1)});
  TrueCostConfig config;
  CHECK(evaluate_true_costs(agents, context, config).at("violation") == 1.0);  // 0.707 > -0.5
  config.protection_threshold_tau_p = 0.8;  // now covered enough
  CHECK(evaluate_true_costs(agents, context, config).at("violation") == 0.0);      // 0.3 m >= 0.2 m
  config.obstacle_threshold_tau_o_m = 0.31;
  CHECK(evaluate_true_costs(agents, context, config).at("violation") == 1.0);
  // A threat exactly at tau_p is covered (the bracket is strict).
  config = TrueCostConfig{};
  const double angle = 2.0 * std::numbers::pi / 3.0;
  const std::vector<Vec2> threat_at_120{Vec2(std::cos(angle), std::sin(angle))};
  const CostContext exact{Vec2(1, 0), &threat_at_120, nullptr};
  // Agent at the origin: angle between threat direction (120 deg) and payload direction (0 deg).
  const TrueCostValues at_threshold = evaluate_true_costs(agents_at({Vec2(0, 0)}), exact, config);
  REQUIRE(at_threshold.at("protection_raw") == Approx(-0.5));
  config.protection_threshold_tau_p = at_threshold.at("protection_raw");
  CHECK(evaluate_true_costs(agents_at({Vec2(0, 0)}), exact, config).at("violation") == 0.0);
}

TEST_CASE("true cost registry by name", "[true_costs]") {
  REQUIRE(true_cost_names() == std::vector<std::string>{"protection", "obstacle", "violation",
                                                       "obstacle_within_radius", "obstacle_nearest"});
  const std::vector<Vec2> threats{Vec2(1, 0.2), Vec2(-0.7, 0.5)};
  const std::vector<Vec2> obstacles{Vec2(0.3, -0.4), Vec2(-0.2, 0.1)};
  const CostContext context{Vec2(0.1, 0.05), &threats, &obstacles};
  const Eigen::Matrix2Xd agents = agents_at({Vec2(0.4, 0.1), Vec2(-0.3, 0.3), Vec2(0.2, -0.25)});
  const TrueCostConfig config;
  const TrueCostValues all = evaluate_true_costs(agents, context, config);
  REQUIRE(all.values.size() == true_cost_registry().size());
  for (const TrueCostDefinition& cost : true_cost_registry()) {
    CHECK(&true_cost(cost.name) == &cost);
    CHECK(evaluate_true_cost(cost, agents, context, config) == all.at(cost.name));
    CHECK(!cost.unit.empty());
    CHECK(!cost.description.empty());
  }
  CHECK_FALSE(true_cost("protection_raw").tabulated);
  try {
    (void)true_cost("protecton");
    FAIL("an unknown name must throw");
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    CHECK(message.find("protecton") != std::string::npos);
    CHECK(message.find("protection, obstacle, violation") != std::string::npos);
  }
  CHECK_THROWS_AS(all.at("speed"), std::invalid_argument);
  CHECK_THROWS_AS(register_true_cost({"obstacle", "1", "twice", {}, true, true_cost("obstacle").value}),
                  std::invalid_argument);
  CHECK_THROWS_AS(register_true_cost({"nothing", "1", "no value", {}, true, nullptr}), std::invalid_argument);
  CHECK_THROWS_WITH(register_true_cost({"nothing", "1", "no value", {}, true, nullptr}),
                    "true cost 'nothing' has no value function");
}

TEST_CASE("true cost config validation names the YAML key, not the member", "[true_costs]") {
  CHECK(validation_message(TrueCostConfig{}) == "");
  CHECK(validation_message(defaults_with(&TrueCostConfig::obstacle_distance_floor_m, 0.0)) ==
        "obstacle_distance_floor_m must be > 0 (1/d needs a floor), got 0");
  CHECK(validation_message(defaults_with(&TrueCostConfig::protection_threshold_tau_p, -1.5)) ==
        "tau_p must lie in [-1, 1] (a cosine), got -1.5");
  CHECK(validation_message(defaults_with(&TrueCostConfig::obstacle_threshold_tau_o_m, std::nan(""))) ==
        "tau_o_m must be a finite number >= 0, got nan");
  CHECK(validation_message(defaults_with(&TrueCostConfig::los_epsilon_m, -1.0)) == "los_epsilon_m must be >= 0, got -1");
}

TEST_CASE("evaluating the true costs does not allocate", "[true_costs]") {
  if (!allocation_counter_linked()) {
    WARN("allocation counting is off in this build (sanitizer)");
    return;
  }
  const std::vector<Vec2> threats{Vec2(1, 0.2), Vec2(-0.7, 0.5), Vec2(0.0, -0.8)};
  const std::vector<Vec2> obstacles{Vec2(0.3, -0.4), Vec2(-0.2, 0.1)};
  const CostContext context{Vec2(0.1, 0.05), &threats, &obstacles};
  const Eigen::Matrix2Xd agents = agents_at({Vec2(0.4, 0.1), Vec2(-0.3, 0.3), Vec2(0.2, -0.25)});
  const TrueCostDefinition& violation = true_cost("violation");
  std::vector<double> values(true_cost_registry().size());
  const AllocationCounter counter;
  evaluate_true_costs(agents, context, TrueCostConfig{}, values);
  const double v = evaluate_true_cost(violation, agents, context, TrueCostConfig{});
  CHECK(counter.calls() == 0);
  CHECK(v == values[static_cast<std::size_t>(true_cost_index("violation"))]);
}

TEST_CASE("a cost context from a scene", "[context]") {
  Scene scene;
  scene.threats = {Vec2(1, 0), Vec2(0, 1)};
  scene.obstacles = {Vec2(-1, 0)};
  const CostContext context = make_cost_context(scene, Vec2(0.2, 0.3));
  CHECK(context.payload == Vec2(0.2, 0.3));
  CHECK(context.threat_positions().size() == 2);
  CHECK(context.obstacle_positions()[0] == Vec2(-1, 0));
  CHECK(CostContext{}.threat_positions().empty());
}
