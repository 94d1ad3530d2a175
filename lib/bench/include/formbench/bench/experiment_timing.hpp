#pragma once
// A whole experiment timed as `formbench run` runs it: run_experiment with make_run_function
// into a fresh folder (nothing to resume), `jobs` worker threads, wall time from the call to its
// return (runs, records, tables). The peak resident memory of the process over the call is read
// from the kernel's high-water mark, reset just before (peak_memory.hpp). The process's CPU time
// over the call (user + system, all threads) divided by the wall time is the number of cores the
// batch actually got: on a machine shared with other work, --jobs 2 cannot be 2x faster than
// --jobs 1 when it only gets 1.2 cores, and this figure tells that apart from a serial batch.
#include <cstdint>
#include <filesystem>
#include <string>

#include "formbench/experiment/experiment_config.hpp"

namespace formbench {

struct ExperimentTiming {
  double wall_s = 0.0;
  double cpu_s = 0.0;       ///< user + system CPU time of the process over the call
  int jobs = 1;
  int runs = 0;             ///< runs executed
  int failed_runs = 0;
  bool complete = false;
  std::uint64_t peak_rss_bytes = 0;
  bool peak_rss_is_phase_peak = false;  ///< false: the reset failed, the figure is the lifetime peak
  double cores_used() const { return wall_s > 0.0 ? cpu_s / wall_s : 0.0; }
};

/// User + system CPU time of this process so far [s] (every thread).
double process_cpu_seconds();

/// Run `experiment` into `folder` (must not hold a previous run). Throws InputError like
/// run_experiment for an unusable folder.
ExperimentTiming time_experiment(const Experiment& experiment, int jobs, const std::filesystem::path& folder);

/// "" when the two output folders hold byte-identical tables.{csv,json,md} and runs/*.json (the
/// same record files on both sides); otherwise the first file that differs or is missing.
/// (manifest.json holds the start time and timing/ the wall times, so they differ by design.)
std::string first_output_difference(const std::filesystem::path& a, const std::filesystem::path& b);

/// A new empty folder under the system temporary folder, removed with everything in it when
/// the object is destroyed.
class TemporaryFolder {
 public:
  explicit TemporaryFolder(const std::string& prefix);
  ~TemporaryFolder();
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace formbench
