#pragma once
// run_trial: one closed-loop trial of a method in a scene (architecture.md §1):
//   look-ahead points -> leader waypoint velocity -> method (planner/controller[/certificate])
//   -> look-ahead map -> Robotarium safety checks -> unicycle step, and the true costs of the
//   state evaluated every step (value only) and averaged over steps.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "formbench/methods/method_config.hpp"
#include "formbench/methods/trial_settings.hpp"
#include "formbench/scene/scene.hpp"

namespace formbench {

struct TrialRequest {
  int steps = 3000;
  std::uint64_t seed = 0;
  std::string observed_true_cost;  ///< for methods that observe one (FP-AW); "" otherwise
  std::string trace_csv;           ///< write a per-step CSV here when not empty
};

/// The run record body: status, means of every true cost, safety counters, method summary.
/// A failure inside the trial (exception, NaN) returns status "failed" with the reason.
nlohmann::json run_trial(const Scene& scene, const MethodConfig& method,
                         const TrialSettings& settings, const TrialRequest& request);

}  // namespace formbench
