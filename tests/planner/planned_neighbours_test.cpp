// The formation planner with neighbour sets chosen per plan (assigned, nearest): the sets come
// from the agents' positions before Adam's iterations and are held during them, and planning
// stays allocation-free once the sets are sized.
#include <catch2/catch.hpp>
#include <cmath>

#include "formbench/core/allocation_counter.hpp"
#include "formbench/planner/formation_planner.hpp"

using namespace formbench;

namespace {

std::vector<BasisSpec> basis_with(NeighbourKind kind) {
  std::vector<BasisSpec> specs;
  for (const std::string& name : paper_basis_function_names()) {
    BasisSpec spec;
    spec.name = name;
    spec.neighbours.kind = kind;
    spec.neighbours.nearest_count = 2;
    specs.push_back(spec);
  }
  return specs;
}

struct Scenario {
  std::vector<Vec2> threats{Vec2(1.0, 0.5), Vec2(-0.8, 0.6), Vec2(0.3, -0.7)};
  std::vector<Vec2> obstacles{Vec2(0.4, 0.1), Vec2(-0.3, -0.4), Vec2(0.9, -0.2)};
  Vec2 payload{0.05, -0.02};
  Eigen::Matrix2Xd agents;
  Scenario() : agents(2, 4) {
    agents << 0.3, -0.2, -0.2, 0.3,
              0.23, 0.23, -0.27, -0.27;
  }
  CostContext context() const { return CostContext{payload, &threats, &obstacles}; }
};

}  // namespace

TEST_CASE("a plan holds the neighbour sets chosen at the agents' positions",
          "[planner][neighbours]") {
  const NeighbourKind kind = GENERATE(NeighbourKind::assigned, NeighbourKind::nearest);
  const Scenario s;
  const CostContext context = s.context();
  FormationPlannerConfig config;
  config.adam.iterations = 200;
  FormationPlanner planner(config, BasisSet(basis_with(kind)), Arena{}, 4);
  const Eigen::VectorXd weights = Eigen::VectorXd::Constant(5, 0.2);
  const FormationPlan& plan = planner.plan(s.agents, context, weights);
  REQUIRE(plan.best_iteration > 0);  // the plan moved away from the agents

  // The same basis prepared at the agents (not at the plan) reproduces the plan's values.
  BasisSet at_agents(basis_with(kind));
  at_agents.prepare(s.agents, context);
  Eigen::VectorXd values(5);
  Eigen::MatrixXd gradients(8, 5);
  at_agents.values_and_gradients(plan.positions, context, values, gradients);
  CHECK(values == plan.basis_values);
  CHECK(weights.dot(values) == plan.surrogate);

  // Preparing the planner again at the same positions changes nothing (plan() prepares too).
  Eigen::VectorXd again(5);
  planner.prepare(s.agents, context);
  planner.basis().values_and_gradients(plan.positions, context, again, gradients);
  CHECK(again == values);
}

TEST_CASE("planning with per-plan neighbour sets does not allocate once sized",
          "[planner][neighbours][allocation]") {
  if (!allocation_counter_linked()) {
    WARN("allocation counting is off in this build (sanitizer)");
    return;
  }
  const NeighbourKind kind = GENERATE(NeighbourKind::assigned, NeighbourKind::nearest);
  const Scenario s;
  const CostContext context = s.context();
  FormationPlanner planner(FormationPlannerConfig{}, BasisSet(basis_with(kind)), Arena{}, 4);
  const Eigen::VectorXd weights = Eigen::VectorXd::Constant(5, 0.2);
  Eigen::Matrix2Xd agents = s.agents;
  double checksum = planner.plan(agents, context, weights).surrogate;
  const AllocationCounter counter;
  for (int call = 0; call < 20; ++call) {
    agents.array() += 0.01;  // new positions, so the sets are chosen afresh each call
    checksum += planner.plan(agents, context, weights).surrogate;
  }
  CHECK(counter.calls() == 0);
  CHECK(std::isfinite(checksum));
}
