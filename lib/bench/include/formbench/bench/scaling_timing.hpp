#pragma once
// How a step's cost grows with the team (bench section `scaling`, docs/performance.md):
//   for each team size N: a generated scene (scaling_scene: N agents on the generator's grid,
//   scaled_entity_count(N) threats and as many obstacles), every method (FP-AW with the exact
//   weights solver observing protection, FP, FS, AF; FS and AF hold the box for N = 4 and the grid shape otherwise), timed as ClosedLoopTrial::step over `steps` steps (R repeats);
//   one more run with a StepProfile gives each phase's share of the step;
//   per method, the growth exponent b of t(N) ~ a N^b by least squares on (log N, log t).
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "formbench/bench/method_throughput.hpp"
#include "formbench/methods/trial_settings.hpp"
#include "formbench/scene/scene.hpp"

namespace formbench {

/// The scene of the scaling section for a team of `agents`; throws std::invalid_argument (from
/// the generator) when it cannot be placed.
Scene scaling_scene(int agents);

/// The methods of the scaling section for a team of `agents` (see above).
std::vector<MethodCase> scaling_method_cases(const std::filesystem::path& root, int agents);

/// b and log a of the least-squares line log t = log a + b log N (needs >= 2 distinct N).
struct PowerLawFit {
  double exponent = 0.0;
  double log_coefficient = 0.0;
};
PowerLawFit fit_power_law(const std::vector<double>& n, const std::vector<double>& t);

/// The whole section as JSON: per N and method the steps/s summary, us/step, the phase shares;
/// per method the fitted exponent. Throws std::runtime_error when a trial fails.
nlohmann::json bench_scaling(const std::filesystem::path& root, const std::vector<int>& agents, int steps,
                             int repeats, const TrialSettings& settings, std::uint64_t seed,
                             std::ostream& progress);

}  // namespace formbench
