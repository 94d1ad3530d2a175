#pragma once
// The planner's two costly calls, timed on FP-AW's configuration in a scene:
//   plan: one FormationPlanner::plan call (Adam: `iterations` gradient steps of the weighted
//         surrogate, each evaluating every basis function and its gradient), from agents that
//         move by a seeded random walk of 5 mm per call (about one simulation step), uniform
//         weights, warm-started from the previous plan as in a trial;
//   fit:  one WeightFitter::fit call on fixed RankOneStatistics, with the exact active-set
//         solver and with Ipopt, the same statistics for both; their ratio is the speed-up.
// The statistics come from `samples` formations: the scene's agents displaced uniformly by up
// to 0.3 m per coordinate (clamped into the arena), with basis values f(x) and the observed
// true cost c*(x), folded in with the config's initial forgetting factor.
#include <cstdint>
#include <string>

#include "formbench/methods/planning_parameters.hpp"
#include "formbench/methods/trial_settings.hpp"
#include "formbench/planner/rank_one_statistics.hpp"
#include "formbench/planner/weight_fit.hpp"
#include "formbench/scene/scene.hpp"

namespace formbench {

/// Seconds per FormationPlanner::plan call over `calls` >= 1 calls (planner from `params`).
double adam_plan_seconds(const Scene& scene, const PlanningParameters& params, int calls, std::uint64_t seed);

/// Statistics as above for the basis of `params` and the true cost `true_cost`.
RankOneStatistics weight_fit_statistics(const Scene& scene, const PlanningParameters& params,
                                        const TrialSettings& settings, const std::string& true_cost,
                                        int samples, std::uint64_t seed);

struct WeightFitTiming {
  double seconds_per_fit = 0.0;
  WeightFitResult result;  ///< of the last call (every call solves the same problem)
};

/// Time `calls` >= 1 fits of the same statistics with `config` (its solver field decides).
/// Throws std::runtime_error when a fit does not end optimal.
WeightFitTiming time_weight_fit(const RankOneStatistics& statistics, const WeightFitConfig& config, int calls);

}  // namespace formbench
