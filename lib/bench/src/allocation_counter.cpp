#include "formbench/bench/allocation_counter.hpp"

#include <stdexcept>

namespace formbench {

AllocationTally allocation_tally() {
  if (!allocation_counter_linked())
    throw std::logic_error(
        "allocation counting needs the counting allocator (link formbench::allocation_hooks, or "
        "configure with -DFORMBENCH_BENCH_COUNT_ALLOCATIONS=ON)");
  return {formbench_allocation_calls(), formbench_allocation_bytes()};
}

}  // namespace formbench
