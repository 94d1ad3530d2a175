#include "formbench/bench/step_allocations.hpp"

#include <stdexcept>

#include "formbench/core/allocation_counter.hpp"

namespace formbench {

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
  TrialRequest request;
  request.steps = warmup_steps + measured_steps;
  request.seed = seed;
  request.observed_true_cost = method.observed_true_cost;
  ClosedLoopTrial trial(scene, method.config, settings, request);
  for (int k = 0; k < warmup_steps; ++k) trial.step();
  const AllocationTally before = allocation_tally();
  for (int k = 0; k < measured_steps; ++k) trial.step();
  const AllocationTally after = allocation_tally();
  a.calls_before = before.calls;
  a.calls_after = after.calls;
  a.bytes_before = before.bytes;
  a.bytes_after = after.bytes;
  return a;
}

nlohmann::json to_json(const StepAllocations& a) {
  return {{"label", a.label},
          {"warmup_steps", a.warmup_steps},
          {"measured_steps", a.measured_steps},
          {"measured_calls", a.measured_calls()},
          {"measured_bytes", static_cast<std::int64_t>(a.bytes_after) - static_cast<std::int64_t>(a.bytes_before)},
          {"calls_per_step", a.calls_per_step()}};
}

}  // namespace formbench
