#include "formbench/bench/experiment_timing.hpp"

#include <stdlib.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "formbench/bench/peak_memory.hpp"
#include "formbench/core/atomic_file.hpp"
#include "formbench/experiment/output_folder.hpp"
#include "formbench/experiment/trial_runner.hpp"

namespace formbench {
namespace fs = std::filesystem;

double process_cpu_seconds() {
  struct rusage usage {};
  if (::getrusage(RUSAGE_SELF, &usage) != 0) return 0.0;
  auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

ExperimentTiming time_experiment(const Experiment& experiment, int jobs, const fs::path& folder) {
  if (jobs < 1) throw std::invalid_argument("time_experiment: jobs must be >= 1");
  RunExperimentOptions options;
  options.jobs = jobs;
  options.output = folder;
  ExperimentTiming t;
  t.jobs = jobs;
  t.peak_rss_is_phase_peak = reset_peak_rss();
  const double cpu_start = process_cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  const RunExperimentResult r = run_experiment(experiment, make_run_function(experiment), options);
  t.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  t.cpu_s = process_cpu_seconds() - cpu_start;
  t.peak_rss_bytes = peak_rss_bytes();
  t.runs = r.batch.ran;
  t.failed_runs = r.failed_runs;
  t.complete = r.complete;
  return t;
}

namespace {

std::vector<std::string> record_names(const fs::path& folder) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder / "runs", ec))
    if (entry.path().extension() == ".json") names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

std::string first_output_difference(const fs::path& a, const fs::path& b) {
  std::vector<fs::path> files = {"tables.csv", "tables.json", "tables.md"};
  const std::vector<std::string> runs_a = record_names(a);
  if (runs_a != record_names(b)) return "runs/ (different record files)";
  for (const std::string& name : runs_a) files.push_back(fs::path("runs") / name);
  for (const fs::path& f : files) {
    if (!fs::is_regular_file(a / f) || !fs::is_regular_file(b / f)) return f.string() + " (missing)";
    if (read_file(a / f) != read_file(b / f)) return f.string();
  }
  return "";
}

TemporaryFolder::TemporaryFolder(const std::string& prefix) {
  std::string pattern = (fs::temp_directory_path() / (prefix + "-XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr)
    throw std::runtime_error("cannot create a temporary folder from " + pattern);
  path_ = pattern;
}

TemporaryFolder::~TemporaryFolder() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

}  // namespace formbench
