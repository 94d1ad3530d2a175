#pragma once
// BatchRunner: runs a list of RunSpecs on a pool of worker threads. Each finished run is written
// atomically to runs/<id>.json with its checksum (formbench/core/checksum.hpp; its wall time to
// timing/<id>.json) the moment it finishes, so a killed batch loses only the runs in flight. Results never depend on the number of workers:
// every draw comes from the run's own seed.
#include <atomic>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "formbench/experiment/run_record.hpp"

namespace formbench {

/// Computes one run's record (without timing). Must not throw for a failing run: the batch runner
/// turns any exception into a failed record anyway, so one run never takes the batch down.
using RunFunction = std::function<nlohmann::json(const RunSpec&)>;

struct BatchOptions {
  int jobs = 1;
  bool progress = false;            ///< a progress line on stderr (the CLI enables it on a TTY)
  const std::atomic<bool>* stop = nullptr;  ///< when set, no new run starts (SIGINT)
};

struct BatchSummary {
  int total = 0, skipped = 0, ran = 0, failed = 0, not_started = 0;
  double wall_s = 0.0;
};

/// The record written for a run that threw: status failed with the reason.
nlohmann::json failed_record(const RunSpec& spec, const std::string& reason);

/// Run `runs` (skipping those in `already_done`) writing into `output_dir`/runs and /timing.
BatchSummary run_batch(const std::vector<RunSpec>& runs, const std::vector<bool>& already_done,
                       const RunFunction& run, const std::filesystem::path& output_dir,
                       const BatchOptions& options);

}  // namespace formbench
