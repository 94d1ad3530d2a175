#pragma once
// Heap allocations per simulation step of a method, measured from outside the trial loop.
// run_trial is one call for a whole trial, so count the allocating calls of a trial of W steps
// and of a trial of W + S steps with the same seed (whose first W steps are the same steps):
//   allocations in steps W .. W+S-1  =  count(W + S) - count(W)
// Set-up and the final run record allocate the same in both, so they cancel. W warm-up steps let
// buffers that grow to a high-water mark (an active set, a row list) reach it first. Needs the
// counting allocator (allocation_counter.hpp); single-threaded.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "formbench/bench/method_throughput.hpp"

namespace formbench {

struct StepAllocations {
  std::string label;
  int warmup_steps = 0;
  int measured_steps = 0;
  std::uint64_t warmup_trial_calls = 0;  ///< allocating calls of the W-step trial
  std::uint64_t longer_trial_calls = 0;  ///< allocating calls of the (W + S)-step trial
  std::uint64_t warmup_trial_bytes = 0;
  std::uint64_t longer_trial_bytes = 0;
  /// Allocating calls in the S measured steps (negative would mean the two trials diverged).
  std::int64_t measured_calls() const {
    return static_cast<std::int64_t>(longer_trial_calls) - static_cast<std::int64_t>(warmup_trial_calls);
  }
  double calls_per_step() const {
    return measured_steps > 0 ? static_cast<double>(measured_calls()) / measured_steps : 0.0;
  }
};

/// Count as above. Throws std::logic_error without the counting allocator, std::invalid_argument
/// for warmup_steps < 1 or measured_steps < 1, std::runtime_error when a trial fails.
StepAllocations count_step_allocations(const Scene& scene, const MethodCase& method,
                                       const TrialSettings& settings, int warmup_steps,
                                       int measured_steps, std::uint64_t seed);

nlohmann::json to_json(const StepAllocations& a);

}  // namespace formbench
