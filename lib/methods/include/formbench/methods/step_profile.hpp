#pragma once
// StepProfile: where a closed-loop step's time goes, for the bench's scaling section
// (docs/performance.md). ClosedLoopTrial and the built-in methods add the wall time of each
// phase when given a profile; without one (every run and test) no clock is read, so profiling
// cannot change a result.
//   costs        the true costs of the state, scored every step
//   planner      FP / FP-AW: the basis values, Adam's plan, Algorithm 1 (with the true cost
//                FP-AW observes) and the Theorem 1 diagnostic
//   controller   the formation controller (Lyapunov or affine, with FS's / AF's slots)
//   certificate  the barrier certificate QP (rows and solve)
//   sim          look-ahead points, the leader's waypoint law, the SI-to-unicycle map, the
//                Robotarium checks and the unicycle step
#include <chrono>

namespace formbench {

struct StepProfile {
  double costs_s = 0.0;
  double planner_s = 0.0;
  double controller_s = 0.0;
  double certificate_s = 0.0;
  double sim_s = 0.0;
  double total_s = 0.0;  ///< whole steps; total - the phases = the rest (copies, dispatch)
  long steps = 0;
};

/// Adds the wall time from construction to destruction to profile->*phase; does nothing, and
/// reads no clock, when profile is null.
class PhaseTimer {
 public:
  PhaseTimer(StepProfile* profile, double StepProfile::*phase) : profile_(profile), phase_(phase) {
    if (profile_) start_ = std::chrono::steady_clock::now();
  }
  ~PhaseTimer() {
    if (profile_)
      profile_->*phase_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

 private:
  StepProfile* profile_;
  double StepProfile::*phase_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace formbench
