#pragma once
// The performance targets formbench is measured against (docs/performance.md), judged from the
// JSON of run_benchmarks. A target whose section did not run is "not measured" (met = null).
//   fs_step            FS step kernel >= 110,000 steps/s on one core (median)
//   certificate_n50    barrier certificate QP at N = 50 under 1.5 ms per call (warm start, median)
//   exact_vs_ipopt     exact weights solver >= 100x faster than Ipopt (median of per-repeat ratios)
//   jobs2_speedup      --jobs 2 >= 1.9x faster than --jobs 1 (median) with byte-identical outputs
//   no_step_allocation zero heap allocations per step for FP-AW (exact solver), FP, FS and AF
//                      (FP-AW with Ipopt is reported beside them: Ipopt allocates by design)
//   peak_memory        peak resident memory of the experiment under 200 MB (the larger of the
//                      --jobs 1 and --jobs 2 peaks; the paper experiment unless --quick)
#include <nlohmann/json.hpp>

namespace formbench {

inline constexpr double kTargetFsStepsPerS = 110000.0;
inline constexpr double kTargetCertificateN50Us = 1500.0;
inline constexpr int kTargetCertificateRobots = 50;
inline constexpr double kTargetExactOverIpopt = 100.0;
inline constexpr double kTargetJobs2Speedup = 1.9;
inline constexpr double kTargetPeakMemoryMb = 200.0;
inline constexpr int kTargetLargeTeamAgents = 50;          ///< issue 15: the large team
inline constexpr double kTargetLargeTeamFpAwStepsPerS = 1000.0;
inline constexpr double kTargetLargeTeamFsStepsPerS = 3000.0;

/// An array of {"id", "target", "measured", "met" (true, false or null), "note"}.
nlohmann::json evaluate_targets(const nlohmann::json& results);

}  // namespace formbench
