#pragma once
// Simulated steps per second of a method over whole trials:
//   steps/s = steps / wall time of one run_trial call (single thread)
// The wall time includes the set-up (method construction from config, initial poses) and the
// run record, both of which are negligible against a few thousand steps; it is what a batch of
// trials actually costs per step.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "formbench/methods/method_config.hpp"
#include "formbench/methods/method_registry.hpp"
#include "formbench/methods/trial.hpp"
#include "formbench/methods/trial_settings.hpp"
#include "formbench/scene/scene.hpp"

namespace formbench {

/// One benchmarked method: its config and, for a method observing a true cost, which one, with
/// what its kind's registry entry says the bench does with it (MethodBenchCase, MethodScalingCase).
struct MethodCase {
  std::string label;               ///< "FP-AW (exact)", "FS", ...
  MethodConfig config;
  std::string observed_true_cost;  ///< "" for methods that observe none
  const MethodKind* kind = nullptr;   ///< the registry entry of config.kind
  bool allocates_by_design = false;
  bool times_planner = false;
  bool times_certificate = false;
  double step_target_steps_per_s = 0.0;        ///< > 0: its step alone is timed and held to this
  double large_team_target_steps_per_s = 0.0;  ///< scaling cases: > 0, held to this at the large team
};

/// The cases of `formbench bench`: every registered kind's bench cases in registry order (FP-AW
/// with the exact and the ipopt weights solver, FP, FS, AF), loaded from root/configs/methods; a
/// kind that observes a true cost observes `observed_true_cost`.
std::vector<MethodCase> benchmark_method_cases(const std::filesystem::path& root,
                                               const std::string& observed_true_cost = "protection");

/// run_trial of `steps` steps for a benchmark case; its record. Throws std::runtime_error naming
/// `purpose` when the trial fails (a benchmark of a failing run would measure the wrong thing).
TrialResult run_benchmark_trial(const Scene& scene, const MethodCase& method, const TrialSettings& settings,
                                   int steps, std::uint64_t seed, const std::string& purpose);

/// Time one trial of `steps` steps and return steps / wall seconds. Throws std::runtime_error
/// when the trial fails (a benchmark of a failing run would time the wrong thing).
double trial_steps_per_second(const Scene& scene, const MethodCase& method,
                              const TrialSettings& settings, int steps, std::uint64_t seed);

/// Steps per second of the real step, ClosedLoopTrial::step(), alone: no construction, no
/// result. What the FS step target of docs/performance.md counts.
double closed_loop_steps_per_second(const Scene& scene, const MethodCase& method,
                                    const TrialSettings& settings, int steps, std::uint64_t seed);

}  // namespace formbench
