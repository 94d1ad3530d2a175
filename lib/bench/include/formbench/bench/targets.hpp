#pragma once
// The performance targets formbench is measured against (docs/performance.md), judged from the
// figures of run_benchmarks. A target whose section did not run is "not measured" (met = null).
//   <case>_step        the step alone of the bench case with a step target (FS: >= 110,000 steps/s
//                      on one core, median; the number is in its kind's registry entry)
//   certificate_n50    barrier certificate QP at N = 50 under 1.5 ms per call (warm start, median)
//   exact_vs_ipopt     exact weights solver >= 100x faster than Ipopt (median of per-repeat ratios)
//   jobs2_speedup      --jobs 2 >= 1.9x faster than --jobs 1 (median) with byte-identical outputs
//   no_step_allocation zero heap allocations per step for every bench case but those that allocate
//                      by design (FP-AW with Ipopt, reported beside them)
//   peak_memory        peak resident memory of the experiment under 200 MB (the larger of the
//                      --jobs 1 and --jobs 2 peaks; the paper experiment unless --quick)
//   <case>_n50         the step of each scaling case with a large-team target at N = 50 agents
//                      (issue 15: FP-AW >= 1,000 and FS >= 3,000 steps/s on one core; the numbers
//                      are in the kinds' registry entries)
// <case> is the case's label in lower case with '-' as '_' (fs_step, fp_aw_n50, fs_n50).
#include <string>
#include <vector>

#include "formbench/bench/bench_results.hpp"

namespace formbench {

inline constexpr double kTargetCertificateN50Us = 1500.0;
inline constexpr int kTargetCertificateRobots = 50;
inline constexpr double kTargetExactOverIpopt = 100.0;
inline constexpr double kTargetJobs2Speedup = 1.9;
inline constexpr double kTargetPeakMemoryMb = 200.0;
inline constexpr int kTargetLargeTeamAgents = 50;  ///< issue 15: the large team

/// Every target, in the order above, judged from `results`.
std::vector<BenchTarget> evaluate_targets(const BenchResults& results);

}  // namespace formbench
