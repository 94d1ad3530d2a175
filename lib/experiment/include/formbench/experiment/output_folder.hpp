#pragma once
// The output folder of an experiment (layout in docs/results.md):
//   manifest.json, runs/<id>.json, timing/<id>.json, tables.{csv,json,md}, runs.csv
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
#include "formbench/experiment/folder_lock.hpp"
#include "formbench/experiment/manifest.hpp"
#include "formbench/experiment/tables.hpp"

namespace formbench {

/// Parse "K/N" (0 <= K < N); throws InputError.
ShardSelection parse_shard(const std::string& text);

struct RunExperimentOptions {
  int jobs = 1;
  ShardSelection shard;
  bool force = false;
  bool progress = false;
  std::optional<std::filesystem::path> output;  ///< overrides the config's output folder
  const std::atomic<bool>* stop = nullptr;
  FolderLockOptions lock{"formbench run"};      ///< one writer per folder (folder_lock.hpp)
};

struct RunExperimentResult {
  std::filesystem::path output;
  BatchSummary batch;
  bool complete = false;          ///< every run of the experiment has a record in the folder
  std::optional<Tables> tables;   ///< written when complete
  int failed_runs = 0;            ///< failed records among all runs in the folder
};

/// Run the experiment's runs (of options.shard) that have no finished record in the output folder,
/// holding the folder's lock. Throws InputError (another config without force), OutputError (the
/// folder or a file cannot be written) or FolderBusyError (another formbench writes there).
RunExperimentResult run_experiment(const Experiment& experiment, const RunFunction& run,
                                   const RunExperimentOptions& options);

/// What `run` would do, without running or writing anything (`formbench run --dry-run`).
struct RunPlan {
  std::filesystem::path output;
  bool folder_exists = false;
  bool not_a_folder = false;                 ///< the output path exists and is a file: a run exits 4
  std::optional<std::string> folder_digest;  ///< digest of the folder's manifest, when it has one
  int total = 0;                   ///< runs of the experiment
  int done = 0;                    ///< of them, with a finished record of this config in the folder
  std::vector<int> shard_sizes;    ///< runs of each shard of options.shard.count
  int shard_runs = 0, shard_done = 0;  ///< the same for shard options.shard.index
  std::optional<LockHolder> busy;  ///< a live formbench holding the folder's lock
};
RunPlan plan_run(const Experiment& experiment, const RunExperimentOptions& options);

/// The manifest written at the start of a run into `folder` (tool, host, time, resolved config,
/// run list).
Manifest make_manifest(const Experiment& experiment, const std::vector<RunSpec>& runs,
                       const ShardSelection& shard, const std::filesystem::path& folder);

/// The manifest.json of an output folder, checked enough to find its runs; throws InputError
/// naming the file when it is missing, unreadable, of a newer major schema or lacks a field the
/// tables need.
Manifest read_manifest(const std::filesystem::path& folder);
/// The finished runs of a complete folder: the manifest's names and, in the manifest's run order,
/// every run's outcome and wall time (timing/<id>.json; none when that file is missing).
struct FolderRuns {
  std::string config_digest;
  int steps = 0;  ///< steps of every trial (config.experiment.steps): the zero rule's resolution
  std::vector<std::string> true_costs, environments, methods;
  std::vector<RunRecord> runs;
  std::vector<std::optional<double>> wall_s;
};
/// Throws InputError when the folder has no readable manifest, or a run has no finished record of
/// the manifest's config.
FolderRuns read_folder_runs(const std::filesystem::path& folder);
/// The tables with the default zero rule (RelativeRule::resolution_of_steps(runs.steps)) or `rule`.
Tables build_tables(const FolderRuns& runs);
Tables build_tables(const FolderRuns& runs, ZeroRule rule);
/// The rule `zero_rule` names for trials of `steps` steps.
RelativeRule relative_rule_for(ZeroRule zero_rule, int steps);

/// Rebuild the tables of a folder from its manifest and run records; throws InputError when a
/// record is missing, unreadable or from another config.
Tables tables_from_folder(const std::filesystem::path& folder);
/// Write tables.{csv,json,md} and runs.csv (each atomically).
void write_tables(const std::filesystem::path& folder, const Tables& tables, const FolderRuns& runs);

/// Join shard folders of one config into `output` (copies the run records, writes the manifest
/// and the tables). Throws InputError when the configs differ or a run is missing.
Tables merge_folders(const std::vector<std::filesystem::path>& shards,
                     const std::filesystem::path& output,
                     const FolderLockOptions& lock = FolderLockOptions{"formbench merge"});

/// Tool identity recorded in manifests.
std::string formbench_version();
std::string formbench_git_commit();
/// 16 hex digits naming the committed sources that build the binary (lib, apps, cmake,
/// CMakeLists.txt at HEAD; cmake/write_build_stamp.cmake): unchanged by a commit that touches only
/// docs, tests, configs or results. Empty outside a git checkout.
std::string formbench_code_digest();

}  // namespace formbench
