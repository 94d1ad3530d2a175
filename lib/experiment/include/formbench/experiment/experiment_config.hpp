#pragma once
// Experiment: the resolved configuration of a batch (configs/<name>.yaml, docs/results.md):
// environments x methods x true costs x trials, steps, master seed and output folder, after
// --set overrides. Loading checks everything and throws InputError naming file, line and field.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "formbench/experiment/run_record.hpp"
#include "formbench/methods/method_config.hpp"
#include "formbench/scene/scene.hpp"
#include "formbench/methods/trial_settings.hpp"

namespace formbench {

/// "key.path=value" split at the first '='; throws InputError when there is no '='.
std::pair<std::string, std::string> parse_override(const std::string& text);

struct Experiment {
  std::string name;
  std::string source_file;
  std::uint64_t seed = 0;
  int steps = 3000;
  int trials = 5;
  std::vector<std::string> true_costs;
  std::filesystem::path output;
  /// The digest of the study plan this experiment runs a cell of (scripts/study,
  /// configs/study/plan.yaml), "" outside a study. Provenance only: it is in the manifest and the
  /// config digest, but not in a run's cache key, since it decides no number.
  std::string study_plan;
  std::vector<Scene> environments;
  std::vector<MethodConfig> methods;
  TrialSettings trial;       ///< simulation and scoring settings shared by every method
  nlohmann::json resolved;   ///< the whole resolved config, methods and scenes included
  std::string digest;        ///< hex digest of `resolved`: what makes two folders compatible
};

/// Load `file` and apply `overrides` ("trials=20", "methods.FP-AW.planner.adam.iterations=50",
/// "methods.FP-AW.planner.basis[protection].zeta_per_m2=25": list elements by [index] or [name]).
Experiment load_experiment(const std::filesystem::path& file,
                           const std::vector<std::string>& overrides = {});

/// The unique runs: a method observing the true cost runs once per true cost, any other once
/// (scored on every true cost); each for every environment and trial. Fixed order.
std::vector<RunSpec> enumerate_runs(const Experiment& experiment);

/// 16-hex-digit FNV-1a digest of a JSON value's canonical dump.
std::string json_digest(const nlohmann::json& value);

}  // namespace formbench
