#include "formbench/bench/planner_timing.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "formbench/core/random.hpp"
#include "formbench/costs/cost_context.hpp"
#include "formbench/costs/true_costs.hpp"
#include "formbench/planner/formation_planner.hpp"

namespace formbench {
namespace {

constexpr double kWalkStepM = 0.005;
constexpr double kSampleSpreadM = 0.3;

Eigen::Matrix2Xd initial_agents(const Scene& scene) {
  return scene.initial_poses().block(0, 1, 2, scene.num_agents());
}

void clamp_into(const Arena& a, Eigen::Matrix2Xd& x) {
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    x(0, i) = std::clamp(x(0, i), a.x_min, a.x_max);
    x(1, i) = std::clamp(x(1, i), a.y_min, a.y_max);
  }
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

double adam_plan_seconds(const Scene& scene, const PlanningParameters& params, int calls, std::uint64_t seed) {
  if (calls < 1) throw std::invalid_argument("adam_plan_seconds: calls must be >= 1");
  FormationPlanner planner(params.planner.planner, BasisSet(params.planner.basis), scene.arena, scene.num_agents());
  const int n = static_cast<int>(params.planner.basis.size());
  const Eigen::VectorXd weights = Eigen::VectorXd::Constant(n, 1.0 / n);
  const CostContext context = make_cost_context(scene, scene.leader.head<2>());
  Rng rng(seed);
  Eigen::Matrix2Xd agents = initial_agents(scene);
  std::vector<Eigen::Matrix2Xd> path;  // drawn before timing: only plan() is timed
  path.reserve(static_cast<std::size_t>(calls));
  for (int t = 0; t < calls; ++t) {
    for (Eigen::Index i = 0; i < agents.size(); ++i) agents.data()[i] += rng.uniform(-kWalkStepM, kWalkStepM);
    clamp_into(scene.arena, agents);
    path.push_back(agents);
  }
  double surrogate_sum = 0.0;
  const auto start = std::chrono::steady_clock::now();
  for (const Eigen::Matrix2Xd& x : path) surrogate_sum += planner.plan(x, context, weights).surrogate;
  const double wall_s = seconds_since(start);
  if (!std::isfinite(surrogate_sum)) throw std::runtime_error("adam_plan_seconds: non-finite surrogate");
  return wall_s / calls;
}

RankOneStatistics weight_fit_statistics(const Scene& scene, const PlanningParameters& params,
                                        const TrialSettings& settings, const std::string& true_cost,
                                        int samples, std::uint64_t seed) {
  if (samples < 1) throw std::invalid_argument("weight_fit_statistics: samples must be >= 1");
  const BasisSet basis(params.planner.basis);
  RankOneStatistics statistics(basis.size());
  const CostContext context = make_cost_context(scene, scene.leader.head<2>());
  const Eigen::Matrix2Xd start = initial_agents(scene);
  Eigen::Matrix2Xd agents(2, scene.num_agents());
  Eigen::VectorXd values(basis.size());
  Rng rng(seed);
  for (int s = 0; s < samples; ++s) {
    for (Eigen::Index i = 0; i < agents.size(); ++i)
      agents.data()[i] = start.data()[i] + rng.uniform(-kSampleSpreadM, kSampleSpreadM);
    clamp_into(scene.arena, agents);
    basis.values(agents, context, values);
    const double cost = evaluate_true_cost(formbench::true_cost(true_cost), agents, context, settings.true_costs);
    statistics.add(values, cost, params.adaptive.forgetting);
  }
  return statistics;
}

WeightFitTiming time_weight_fit(const RankOneStatistics& statistics, const WeightFitConfig& config, int calls) {
  if (calls < 1) throw std::invalid_argument("time_weight_fit: calls must be >= 1");
  WeightFitter fitter(config);
  WeightFitTiming t;
  const auto start = std::chrono::steady_clock::now();
  for (int c = 0; c < calls; ++c) fitter.fit(statistics, t.result);
  t.seconds_per_fit = seconds_since(start) / calls;
  if (!t.result.ok())
    throw std::runtime_error(std::string("time_weight_fit: the ") + to_string(config.solver) +
                             " fit ended " + to_string(t.result.status) + ": " + t.result.solver_message);
  return t;
}

}  // namespace formbench
