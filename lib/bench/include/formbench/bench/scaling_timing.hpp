#pragma once
// How a step's cost grows with the team (bench section `scaling`, docs/performance.md):
//   for each team size N: a generated scene (scaling_scene: N agents on the generator's grid,
//   scaled_entity_count(N) threats and as many obstacles), every registered kind's scaling cases
//   (FP-AW with the exact weights solver observing protection, FP, FS, AF; FS and AF hold the box
//   for N = 4 and the grid shape otherwise), timed as ClosedLoopTrial::step over `steps` steps
//   (R repeats); one more run with a StepProfile gives each phase's share of the step;
//   per method, the growth exponent b of t(N) ~ a N^b by least squares on (log N, log t).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "formbench/bench/method_throughput.hpp"
#include "formbench/bench/sample_summary.hpp"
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

/// Each phase's share of a profiled step (StepProfile); rest = what no phase timer covers.
struct PhaseShares {
  double planner = 0.0, certificate = 0.0, controller = 0.0, costs = 0.0, sim = 0.0, rest = 0.0;
  /// (name, share) in the names' alphabetical order, the order of the JSON object.
  std::vector<std::pair<std::string, double>> named() const;
  /// The largest share and its name (the first in named() order on a tie): the step's dominant phase.
  std::pair<std::string, double> largest() const;
};

/// Adam steps per plan over the profiled run, as the planning kinds' method summary reports them.
struct AdamIterations {
  double mean = 0.0;
  int p95 = 0;
  int max = 0;
};

struct ScalingCase {
  std::string label;
  std::string kind;
  SampleSummary steps_per_s;
  double us_per_step = 0.0;
  PhaseShares shares;
  std::optional<AdamIterations> adam_iterations;  ///< planning kinds only
  double large_team_target_steps_per_s = 0.0;    ///< from the kind's scaling case (0: none)
};

struct ScalingSize {
  int agents = 0;
  int robots = 0;
  std::size_t threats = 0;
  std::size_t obstacles = 0;
  std::vector<ScalingCase> cases;
};

struct ScalingFit {
  std::string label;
  PowerLawFit fit;
};

struct ScalingSection {
  int steps = 0;
  std::uint64_t scene_seed = 0;
  std::string entities_rule;
  std::vector<ScalingSize> sizes;
  std::vector<ScalingFit> fits;  ///< per method, when >= 2 sizes ran
};

/// The whole section: per N and method the steps/s summary, us/step, the phase shares; per
/// method the fitted exponent. Throws std::runtime_error when a trial fails.
ScalingSection bench_scaling(const std::filesystem::path& root, const std::vector<int>& agents, int steps,
                             int repeats, const TrialSettings& settings, std::uint64_t seed,
                             std::ostream& progress);

}  // namespace formbench
