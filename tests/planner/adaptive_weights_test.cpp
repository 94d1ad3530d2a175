// AdaptiveWeights, Algorithm 1 lines 12-17 (the validation), with hand-made inputs: each branch
// (both conditions hold -> redraw w and tau_x from the rng, a = true; either fails -> a = false,
// nothing drawn) for both validation points, and that lines 1-7 then run with the new a.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "formbench/planner/adaptive_weights.hpp"

using namespace formbench;

namespace {

AdaptiveWeightsConfig config_with(ValidationPoint point) {
  AdaptiveWeightsConfig config;
  config.validation = point;
  return config;
}

Eigen::Matrix2Xd at(double x) {
  Eigen::Matrix2Xd p(2, 1);
  p << x, 0.0;
  return p;
}

// Moves of 0.1 m and true-cost changes of 0.5 pass line 1's uniqueness test (tau_c = 1e-4,
// tau_x <= 0.01 m whatever the redraw), so line 1 is decided by a alone unless c* repeats.
const Eigen::Vector2d kBasis(1.0, 2.0);

struct Case {
  double true_cost_next;   // c*_{t+1}, against c*_t = 1
  double surrogate_next;   // c_{t+1}, against c_t = 2
  bool redraw;             // expected outcome of line 12
};

// Each branch of line 12, for both validation points.
const std::vector<Case> kValidationCases = {
    {1.5, 1.0, true},    // c* rose, c fell: redraw
    {1.0, 2.0, true},    // both equal: >= and <= hold
    {0.5, 1.0, false},   // c* fell
    {1.5, 2.5, false}};  // c rose

/// Where each case of line 12 starts: the weights validating at `point` after their first
/// observe (c*_t = 1 at x = 0), the rng validate() draws from, and a copy of it (what a redraw
/// must draw).
struct ValidationStart {
  AdaptiveWeightsConfig config;
  AdaptiveWeights aw;
  Rng rng;
  Rng expected;
};
ValidationStart validation_start(ValidationPoint point) {
  const AdaptiveWeightsConfig config = config_with(point);
  AdaptiveWeights aw(Eigen::Vector2d(0.5, 0.5), config);
  aw.observe(1.0, kBasis, at(0.0));  // c*_t = 1
  const Rng rng(17);
  return {config, aw, rng, rng};
}

/// After line 12: one redraw of forgetting and tau_x (the next two draws of `expected`, the rng's
/// state before validating), or the configured values kept.
void check_outcome(const AdaptiveWeights& aw, const AdaptiveWeightsConfig& config, bool redraw,
                   Rng& expected) {
  CHECK(aw.stats().redraws == (redraw ? 1 : 0));
  if (redraw) {
    CHECK(aw.forgetting() == expected.uniform(config.forgetting_range[0], config.forgetting_range[1]));
    CHECK(aw.tau_x_m() == expected.uniform(config.tau_x_range_m[0], config.tau_x_range_m[1]));
  } else {
    CHECK(aw.forgetting() == config.forgetting);
    CHECK(aw.tau_x_m() == config.tau_x_m);
  }
}

}  // namespace

TEST_CASE("validation point names", "[adaptive][validation]") {
  CHECK(std::string(to_string(ValidationPoint::kPlan)) == "plan");
  CHECK(std::string(to_string(ValidationPoint::kNextState)) == "next_state");
  CHECK(enum_from_string<ValidationPoint>("plan") == ValidationPoint::kPlan);
  CHECK(enum_from_string<ValidationPoint>("next_state") == ValidationPoint::kNextState);
  CHECK_FALSE(enum_from_string<ValidationPoint>("next").has_value());
  CHECK(AdaptiveWeightsConfig{}.validation == ValidationPoint::kPlan);  // the default
}

TEST_CASE("validation at the plan: lines 12-17 decided in validate()", "[adaptive][validation]") {
  const Case c = GENERATE(from_range(kValidationCases));
  CAPTURE(c.true_cost_next, c.surrogate_next);
  auto [config, aw, rng, expected] = validation_start(ValidationPoint::kPlan);
  REQUIRE(aw.validates_at_plan());
  aw.validate(2.0, c.true_cost_next, c.surrogate_next, rng);
  CHECK_FALSE(aw.validation_pending());
  CHECK(aw.active() == c.redraw);
  check_outcome(aw, config, c.redraw, expected);
  CHECK(rng.next_u64() == expected.next_u64());  // exactly two draws on a redraw, none otherwise
  // The next observe runs lines 1-7 with that a, and its true cost does not revisit line 12
  // (a c* far below c*_t would have said "false").
  aw.observe(-5.0, kBasis, at(0.1));
  CHECK(aw.active() == c.redraw);
  CHECK(aw.stats().gate_open == (c.redraw ? 1 : 0));
  CHECK(aw.stats().redraws == (c.redraw ? 1 : 0));
}

TEST_CASE("validation at the next state: lines 12-17 completed by the next observe()",
          "[adaptive][validation]") {
  const Case c = GENERATE(from_range(kValidationCases));
  CAPTURE(c.true_cost_next, c.surrogate_next);
  auto [config, aw, rng, expected] = validation_start(ValidationPoint::kNextState);
  REQUIRE_FALSE(aw.validates_at_plan());
  // The true cost at the plan is not read: give one that would decide the other way.
  const double at_plan = c.true_cost_next >= 1.0 ? -100.0 : 100.0;
  aw.validate(2.0, at_plan, c.surrogate_next, rng);
  CHECK(aw.validation_pending());
  CHECK(aw.active());  // a_0 = true, not decided yet
  CHECK(aw.stats().redraws == 0);
  {
    Rng untouched = expected;
    Rng probe = rng;
    CHECK(probe.next_u64() == untouched.next_u64());  // nothing drawn yet
  }
  // The next planning step observes c*_{t+1} at the agents' state.
  aw.observe(c.true_cost_next, kBasis, at(0.1));
  CHECK_FALSE(aw.validation_pending());
  CHECK(aw.active() == c.redraw);
  check_outcome(aw, config, c.redraw, expected);
  CHECK(rng.next_u64() == expected.next_u64());
  // Lines 1-7 of that same observe ran with the new a: the gate opened exactly when a_{t+1} is
  // true and the sample is unique (in the tie case c*_{t+1} = c*_t it is not: |d_c| <= tau_c).
  const bool unique = std::fabs(c.true_cost_next - 1.0) > config.tau_c;
  CHECK(aw.stats().gate_open == (c.redraw && unique ? 1 : 0));
  CHECK(aw.stats().steps == 2);
}

TEST_CASE("next_state: a closed gate stays closed until a validation re-arms it",
          "[adaptive][validation]") {
  AdaptiveWeights aw(Eigen::Vector2d(0.5, 0.5), config_with(ValidationPoint::kNextState));
  Rng rng(5);
  aw.observe(1.0, kBasis, at(0.0));
  aw.validate(2.0, 0.0, 1.0, rng);
  aw.observe(0.5, kBasis, at(0.1));  // c* fell: a = false, the gate stays shut
  CHECK_FALSE(aw.active());
  CHECK(aw.stats().gate_open == 0);
  aw.validate(2.0, 0.0, 1.0, rng);
  aw.observe(0.2, kBasis, at(0.2));  // fell again: still false
  CHECK(aw.stats().gate_open == 0);
  aw.validate(2.0, 0.0, 1.0, rng);
  aw.observe(0.9, kBasis, at(0.3));  // rose, with c falling: re-armed, and this sample is used
  CHECK(aw.active());
  CHECK(aw.stats().gate_open == 1);
  CHECK(aw.stats().redraws == 1);
  // Without a validate() in between nothing is pending, and a stays as it is.
  aw.observe(0.1, kBasis, at(0.4));
  CHECK(aw.active());
  CHECK(aw.stats().gate_open == 2);
}
