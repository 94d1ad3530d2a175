#pragma once
// The output folder of an experiment (layout in docs/results.md):
//   manifest.json, runs/<id>.json, timing/<id>.json, tables.{csv,json,md}
// Resume: a run whose record exists with the same config digest is not run again.
// A folder holding another config is refused unless `force`.
#include <atomic>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "formbench/experiment/batch_runner.hpp"
#include "formbench/experiment/experiment_config.hpp"
#include "formbench/experiment/tables.hpp"

namespace formbench {

struct ShardSelection {
  int index = 0;  ///< 0-based
  int count = 1;
};
/// Parse "K/N" (0 <= K < N); throws InputError.
ShardSelection parse_shard(const std::string& text);

struct RunExperimentOptions {
  int jobs = 1;
  ShardSelection shard;
  bool force = false;
  bool progress = false;
  std::optional<std::filesystem::path> output;  ///< overrides the config's output folder
  const std::atomic<bool>* stop = nullptr;
};

struct RunExperimentResult {
  std::filesystem::path output;
  BatchSummary batch;
  bool complete = false;          ///< every run of the experiment has a record in the folder
  std::optional<Tables> tables;   ///< written when complete
  int failed_runs = 0;            ///< failed records among all runs in the folder
};

RunExperimentResult run_experiment(const Experiment& experiment, const RunFunction& run,
                                   const RunExperimentOptions& options);

/// The manifest written at the start of a run (tool, host, time, resolved config, run list).
nlohmann::json make_manifest(const Experiment& experiment, const std::vector<RunSpec>& runs,
                             const ShardSelection& shard);

/// Rebuild the tables of a folder from its manifest and run records; throws InputError when a
/// record is missing, unreadable or from another config.
Tables tables_from_folder(const std::filesystem::path& folder);
void write_tables(const std::filesystem::path& folder, const Tables& tables);

/// Join shard folders of one config into `output` (copies the run records, writes the manifest
/// and the tables). Throws InputError when the configs differ or a run is missing.
Tables merge_folders(const std::vector<std::filesystem::path>& shards,
                     const std::filesystem::path& output);

/// Tool identity recorded in manifests.
std::string formbench_version();
std::string formbench_git_commit();

}  // namespace formbench
