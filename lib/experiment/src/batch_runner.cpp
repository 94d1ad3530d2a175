#include "formbench/experiment/batch_runner.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <mutex>

#include "formbench/core/atomic_file.hpp"
#include "formbench/core/checksum.hpp"
#include "formbench/core/output_error.hpp"
#include "formbench/core/parallel_for.hpp"
#include "formbench/core/printf_text.hpp"

namespace formbench {
namespace fs = std::filesystem;

std::string run_record_text(const RunRecord& record) { return with_checksum(to_json(record)).dump(1) + "\n"; }

namespace {
std::string format_duration(double s) {
  const long t = static_cast<long>(s + 0.5);
  return printf_text("%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
}
}  // namespace

BatchSummary run_batch(const std::vector<RunSpec>& runs, const std::vector<bool>& already_done,
                       const RunFunction& run, const fs::path& output_dir, const BatchOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  for (const char* sub : {"runs", "timing"}) {
    std::error_code ec;
    fs::create_directories(output_dir / sub, ec);
    if (ec) throw OutputError(output_dir / sub, "cannot create folder", ec.value());
  }
  BatchSummary summary;
  summary.total = static_cast<int>(runs.size());
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (i < already_done.size() && already_done[i]) ++summary.skipped;
    else todo.push_back(i);
  }
  std::mutex mutex;  // guards summary counters and the progress line
  int done = 0;
  auto report = [&] {
    if (!options.progress) return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    const double eta = done > 0 ? elapsed / done * (static_cast<double>(todo.size()) - done) : 0.0;
    std::fprintf(stderr, "\r[%d/%zu] runs done, elapsed %s, eta %s, %d failed   ", done, todo.size(),
                 format_duration(elapsed).c_str(), done > 0 ? format_duration(eta).c_str() : "?",
                 summary.failed);
    std::fflush(stderr);
  };
  // Each run writes only its own files, so the order the workers take runs in changes no byte.
  // An exception (an output that cannot be written, or any other error of the batch itself: a
  // run's own failure is a failed record) stops the batch; parallel_for rethrows the first, with
  // its type (an OutputError is exit 4), once the runs in flight are done.
  try {
    parallel_for(
        todo.size(), std::max(1, options.jobs),
        [&](std::size_t k) {
          const RunSpec& spec = runs[todo[k]];
          const auto t0 = Clock::now();
          const RunRecord record = run(spec);
          const RunTiming timing{spec.id, std::chrono::duration<double>(Clock::now() - t0).count()};
          write_file_atomically(output_dir / "timing" / (spec.id + ".json"), to_json(timing).dump() + "\n");
          write_file_atomically(output_dir / "runs" / (spec.id + ".json"), run_record_text(record));
          std::lock_guard<std::mutex> lock(mutex);
          ++done;
          ++summary.ran;
          if (!record.ok()) ++summary.failed;
          report();
        },
        options.stop);
  } catch (...) {
    if (options.progress && !todo.empty()) std::fprintf(stderr, "\n");
    throw;
  }
  if (options.progress && !todo.empty()) std::fprintf(stderr, "\n");
  summary.not_started = static_cast<int>(todo.size()) - summary.ran;
  summary.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return summary;
}

}  // namespace formbench
