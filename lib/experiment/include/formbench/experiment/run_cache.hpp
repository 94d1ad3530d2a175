#pragma once
// RunCache: finished run records stored by the digest of everything that decides them, so a
// study or sweep that repeats a run (same scene, method config, trial settings, seed, steps,
// observed true cost, and formbench build) reads it instead of simulating it again. A record read
// from the cache is byte-identical to the one the run would write (docs/results.md, "Run cache").
#include <atomic>
#include <filesystem>
#include <string>

#include "formbench/experiment/batch_runner.hpp"
#include "formbench/experiment/experiment_config.hpp"

namespace formbench {

/// 16-hex-digit digest of one run's inputs: its scene, method config, the experiment's trial and
/// scoring settings, steps, seed, observed true cost and the formbench build (version and the
/// digest of the committed code, formbench_code_digest; for a build of a dirty tree the commit
/// and the executable's size and modification time instead, so a rebuild never reuses). The compiler and its flags are not in it: keep one cache per build folder.
std::string run_input_digest(const Experiment& experiment, const RunSpec& spec);

/// Where a cache entry that fails its check is moved: `cache_dir`/corrupt/<digest>.json.
inline constexpr const char* kCorruptFolder = "corrupt";

/// What a cached run function did, for the run's summary line (updated from every worker).
struct RunCacheStats {
  std::atomic<int> read{0};     ///< runs served from the cache
  std::atomic<int> stored{0};   ///< runs simulated and stored
  std::atomic<int> damaged{0};  ///< entries that failed their check and were run again
};

/// Wraps `run`: a run whose digest has an ok record in `cache_dir` whose checksum holds returns
/// that record (with this spec's id fields); any other runs and, when ok, is stored there
/// (atomically, with its checksum). An entry that fails its checksum, does not parse or carries
/// none is moved to kCorruptFolder with a warning naming it, and the run is done again; one that
/// cannot be read is warned about and run. Failed runs are never stored, so a transient failure is
/// retried; a cache that cannot be written is warned about and skipped. `cache_dir` is created when
/// missing (OutputError when it cannot be). Throws InputError for a build without a commit stamp
/// (it could not be told apart from another build).
RunFunction cached_run_function(const Experiment& experiment, RunFunction run,
                                const std::filesystem::path& cache_dir, RunCacheStats* stats = nullptr);

}  // namespace formbench
