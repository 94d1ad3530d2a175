#pragma once
// run_batch: runs a list of RunSpecs on worker threads (parallel_for, formbench/core/parallel_for.hpp). Each finished run is written
// atomically to runs/<id>.json with its checksum (formbench/core/checksum.hpp; its wall time to
// timing/<id>.json) the moment it finishes, so a killed batch loses only the runs in flight. Results never depend on the number of workers:
// every draw comes from the run's own seed.
#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "formbench/experiment/run_record.hpp"

namespace formbench {

/// Computes one run's record (without timing). A run that fails returns a failed record (the trial
/// catches its own failures: run_trial, formbench/methods/trial.hpp); an exception is an error of
/// the batch itself (an output that cannot be written, a bug), which stops it.
using RunFunction = std::function<RunRecord(const RunSpec&)>;

struct BatchOptions {
  int jobs = 1;
  bool progress = false;            ///< a progress line on stderr (the CLI enables it on a TTY)
  const std::atomic<bool>* stop = nullptr;  ///< when set, no new run starts (SIGINT)
};

struct BatchSummary {
  int total = 0, skipped = 0, ran = 0, failed = 0, not_started = 0;
  double wall_s = 0.0;
};

/// The text of runs/<id>.json: the record with its checksum.
std::string run_record_text(const RunRecord& record);

/// Run `runs` (skipping those in `already_done`) writing into `output_dir`/runs and /timing. The
/// first exception of a run function or a write stops the batch (runs in flight finish) and is
/// rethrown once the workers are done.
BatchSummary run_batch(const std::vector<RunSpec>& runs, const std::vector<bool>& already_done,
                       const RunFunction& run, const std::filesystem::path& output_dir,
                       const BatchOptions& options);

}  // namespace formbench
