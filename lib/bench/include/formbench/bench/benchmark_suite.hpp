#pragma once
// The measurements of `formbench bench` (docs/performance.md), each repeated R times and
// summarised by median and spread (sample_summary.hpp), in sections:
//   methods      steps/s of whole single-threaded trials on environments/env1.yaml (5 robots)
//                of every registered kind's bench cases (FP-AW with the exact and the ipopt
//                weights solver, FP, FS, AF), and the step alone (ClosedLoopTrial::step,
//                method_throughput.hpp) of the case held to a step target (FS)
//   allocations  heap allocations per step of each case (step_allocations.hpp); only when
//                the counting allocator is linked, otherwise recorded as not measured
//   certificate  barrier-certificate QP per call at N = 5, 10, 20, 50, warm and cold, with the
//                certificate settings of the case that times it (FS)
//   planner      one Adam planning call and one weight fit per solver (and their ratio), on the
//                case that times the planner (FP-AW with the exact solver)
//   scaling      steps/s of every kind's scaling cases for teams of 4 to 50 agents on generated
//                scenes, the growth exponent and the profile of a step (scaling_timing.hpp)
//   experiment   configs/paper.yaml (configs/smoke.yaml with --quick) with --jobs 1 and 2:
//                wall times, speed-up, byte-identical outputs, peak resident memory
// Which case serves which section is said by its kind's registry entry (MethodBench,
// method_registry.hpp). The figures are typed (bench_results.hpp); targets.hpp judges them.
#include <filesystem>
#include <ostream>

#include "formbench/bench/bench_plan.hpp"
#include "formbench/bench/bench_results.hpp"

namespace formbench {

/// The folder holding environments/env1.yaml and configs/paper.yaml: `start` or one of its
/// parents, else the source folder formbench was built from. Throws InputError when none has them.
std::filesystem::path find_repository_root(const std::filesystem::path& start);

/// Run the sections and judge the targets; progress lines go to `progress`. Throws InputError
/// for unreadable configs and std::runtime_error when a benchmarked trial or experiment fails.
BenchResults run_benchmarks(const BenchOptions& options, std::ostream& progress);

}  // namespace formbench
