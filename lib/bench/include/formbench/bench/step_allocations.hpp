#pragma once
// Heap allocations per simulation step of a method: the real step (ClosedLoopTrial::step) runs W
// warm-up steps, then the allocator's counters are read around S more steps. The warm-up lets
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
  std::uint64_t calls_before = 0, calls_after = 0;  ///< allocator counters around the measured steps
  std::uint64_t bytes_before = 0, bytes_after = 0;
  /// Allocating calls in the measured steps.
  std::int64_t measured_calls() const {
    return static_cast<std::int64_t>(calls_after) - static_cast<std::int64_t>(calls_before);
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
