#pragma once
// The measurements of `formbench bench` (docs/performance.md), each repeated R times and
// summarised by median and spread (sample_summary.hpp), in sections:
//   methods      steps/s of whole single-threaded trials on environments/env1.yaml (5 robots)
//                for FP-AW (exact and ipopt weights solver), FP, FS, AF, and the FS step
//                step alone (ClosedLoopTrial::step, method_throughput.hpp)
//   allocations  heap allocations per step of each method (step_allocations.hpp); only when
//                the counting allocator is linked, otherwise recorded as not measured
//   certificate  barrier-certificate QP per call at N = 5, 10, 20, 50, warm and cold
//   planner      one Adam planning call and one weight fit per solver (and their ratio)
//   scaling      steps/s of every method for teams of 4 to 50 agents on generated scenes, the
//                growth exponent and the profile of a step (scaling_timing.hpp)
//   experiment   configs/paper.yaml (configs/smoke.yaml with --quick) with --jobs 1 and 2:
//                wall times, speed-up, byte-identical outputs, peak resident memory
// Everything is written to one JSON document; targets.hpp judges it against the targets.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

namespace formbench {

/// Section names in the order they run.
const std::vector<std::string>& known_bench_sections();

struct BenchOptions {
  bool quick = false;                 ///< smaller sizes and the smoke experiment
  int repeats = 0;                    ///< R; 0 means 5, or 3 with quick
  std::filesystem::path root;         ///< repository root; empty: find_repository_root()
  std::vector<std::string> sections;  ///< empty: every section
  std::uint64_t seed = 1;             ///< seeds every trial and random input of the benchmark
  /// Throws std::invalid_argument naming the bad field (repeats < 0, unknown section).
  void validate() const;
};

/// The sizes a run uses, derived from the options (recorded in the JSON).
struct BenchPlan {
  int repeats = 5;
  int trial_steps = 3000;          ///< steps of each timed trial and of the FS kernel
  int allocation_warmup_steps = 100;    ///< as tests/bench/step_allocations_test.cpp
  int allocation_measured_steps = 1500;
  std::vector<int> certificate_robots{5, 10, 20, 50};
  int certificate_calls = 2000;
  int plan_calls = 200;
  int fit_samples = 200;
  int exact_fit_calls = 2000;
  int ipopt_fit_calls = 50;
  std::vector<int> scaling_agents{4, 8, 16, 32, 50};
  int scaling_steps = 600;
  std::filesystem::path experiment_config = "configs/paper.yaml";  ///< relative to the root
  std::vector<std::string> sections;
};
BenchPlan make_bench_plan(const BenchOptions& options);
nlohmann::json to_json(const BenchPlan& plan);

/// The folder holding environments/env1.yaml and configs/paper.yaml: `start` or one of its
/// parents, else the source folder formbench was built from. Throws InputError when none has them.
std::filesystem::path find_repository_root(const std::filesystem::path& start);

/// Run the sections; progress lines go to `progress`. Throws InputError for unreadable configs
/// and std::runtime_error when a benchmarked trial or experiment fails.
nlohmann::json run_benchmarks(const BenchOptions& options, std::ostream& progress);

}  // namespace formbench
