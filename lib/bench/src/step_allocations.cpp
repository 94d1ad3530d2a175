#include "formbench/bench/step_allocations.hpp"

#include <stdexcept>

#include "formbench/bench/allocation_counter.hpp"

namespace formbench {
namespace {

AllocationTally trial_allocations(const Scene& scene, const MethodCase& method,
                                  const TrialSettings& settings, int steps, std::uint64_t seed) {
  const AllocationTally before = allocation_tally();
  const nlohmann::json record = run_benchmark_trial(scene, method, settings, steps, seed, "allocation-count");
  const AllocationTally after = allocation_tally();
  // The record's allocations are the same in both trials (same keys, same string lengths), and
  // the status check on an ok record allocates nothing, so both cancel in the difference.
  return {after.calls - before.calls, after.bytes - before.bytes};
}

}  // namespace

StepAllocations count_step_allocations(const Scene& scene, const MethodCase& method,
                                       const TrialSettings& settings, int warmup_steps,
                                       int measured_steps, std::uint64_t seed) {
  if (warmup_steps < 1 || measured_steps < 1)
    throw std::invalid_argument("count_step_allocations: warm-up and measured steps must be >= 1");
  (void)allocation_tally();  // fail before running anything when the counter is missing
  StepAllocations a;
  a.label = method.label;
  a.warmup_steps = warmup_steps;
  a.measured_steps = measured_steps;
  const AllocationTally shorter = trial_allocations(scene, method, settings, warmup_steps, seed);
  const AllocationTally longer =
      trial_allocations(scene, method, settings, warmup_steps + measured_steps, seed);
  a.warmup_trial_calls = shorter.calls;
  a.longer_trial_calls = longer.calls;
  a.warmup_trial_bytes = shorter.bytes;
  a.longer_trial_bytes = longer.bytes;
  return a;
}

nlohmann::json to_json(const StepAllocations& a) {
  return {{"label", a.label},
          {"warmup_steps", a.warmup_steps},
          {"measured_steps", a.measured_steps},
          {"warmup_trial_calls", a.warmup_trial_calls},
          {"longer_trial_calls", a.longer_trial_calls},
          {"measured_calls", a.measured_calls()},
          {"measured_bytes", static_cast<std::int64_t>(a.longer_trial_bytes) -
                                 static_cast<std::int64_t>(a.warmup_trial_bytes)},
          {"calls_per_step", a.calls_per_step()}};
}

}  // namespace formbench
