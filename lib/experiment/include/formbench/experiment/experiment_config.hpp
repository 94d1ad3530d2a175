#pragma once
// Experiment: the resolved configuration of a batch (configs/<name>.yaml, docs/results.md):
// environments x methods x true costs x trials, steps, master seed and output folder, after
// --set overrides. Loading checks everything and throws InputError naming file, line and field.
// The resolved config (the manifest's `config`) is written from the structs by their field lists,
// every default that applied included, and the config digest is made from it.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "formbench/core/fields.hpp"
#include "formbench/experiment/run_record.hpp"
#include "formbench/methods/method_config.hpp"
#include "formbench/methods/trial_settings.hpp"
#include "formbench/scene/scene.hpp"

namespace formbench {

/// "key.path=value" split at the first '='; throws InputError when there is no '='.
std::pair<std::string, std::string> parse_override(const std::string& text);

struct Experiment {
  // The experiment file's keys: the file must give every one but study_plan and the sections of
  // `trial` (a typo must never fall back to a default).
  std::string name;
  std::uint64_t seed = 0;       ///< in [0, 2^62]
  int steps = 0;                ///< of every trial, in [1, 10^7]
  int trials = 0;               ///< per (environment, method, observed true cost), in [1, 10^5]
  std::vector<std::string> true_costs;         ///< tabulated ones, in table order
  std::vector<std::string> environment_files;  ///< scene files, as written (relative to this file)
  std::vector<std::string> method_files;       ///< method files, as written
  std::string output;           ///< the output folder, as written (output_folder: where it is)
  /// The digest of the study plan this experiment runs a cell of (scripts/study,
  /// configs/study/plan.yaml), "" outside a study. Provenance only: it is in the manifest and the
  /// config digest, but not in a run's cache key, since it decides no number.
  std::string study_plan;
  TrialSettings trial;          ///< simulation and scoring settings shared by every method

  /// Throws FieldError naming the key (the checks that need no other file).
  void validate() const;
  template <class Archive>
  void serialize(Archive& a) {
    a.required_field("name", name);
    a.required_field("seed", seed);
    a.required_field("steps", steps);
    a.required_field("trials", trials);
    a.required_field("true_costs", true_costs);
    a.required_field("environments", environment_files);
    a.required_field("methods", method_files);
    a.required_field("output", output);
    a.field("study_plan", study_plan);
    a.inline_fields(trial);
  }

  // What the files above hold, and where.
  std::string source_file;                    ///< the experiment file (a manifest, when replayed)
  std::filesystem::path output_folder;        ///< `output` resolved against the experiment file
  std::vector<Scene> environments;
  std::vector<MethodConfig> methods;
  nlohmann::json resolved;   ///< resolved_config(*this), or a replayed manifest's config as stored
  std::string digest;        ///< config_digest_of(resolved): what makes two folders compatible
};

/// Load `file` and apply `overrides` ("trials=20", "methods.FP-AW.planner.adam.iterations=50",
/// "methods.FP-AW.planner.basis[protection].zeta_per_m2=25": list elements by [index] or [name]).
Experiment load_experiment(const std::filesystem::path& file,
                           const std::vector<std::string>& overrides = {});

/// The resolved config of an experiment, from its structs: `experiment` (the experiment file's
/// keys), `environments` (each file and its scene's text) and `methods` (each file and its
/// config), every default that applied included.
nlohmann::json resolved_config(const Experiment& experiment);

/// The config digest: json_digest of `resolved` without the file paths it names (the experiment's
/// environments, methods and output, each environment's and method's `file`). Where the files
/// are decides nothing, so the same experiment has one digest in every checkout.
std::string config_digest_of(const nlohmann::json& resolved);

/// The unique runs: a method observing the true cost runs once per true cost, any other once
/// (scored on every true cost); each for every environment and trial. Fixed order.
std::vector<RunSpec> enumerate_runs(const Experiment& experiment);

/// 16-hex-digit FNV-1a digest of a JSON value's canonical dump.
std::string json_digest(const nlohmann::json& value);

}  // namespace formbench
