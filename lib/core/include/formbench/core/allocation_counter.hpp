#pragma once
// The counting allocator: src/allocation_hooks.cpp (target formbench::allocation_hooks) defines
// malloc, calloc, realloc, free, posix_memalign, aligned_alloc and memalign for the executable
// that links it (ELF symbol interposition, which glibc supports for replacing its allocator);
// each counts the call and forwards to glibc's own __libc_* entry point, so the heap is glibc's.
// Counting at the C level sees both kinds of heap use in formbench: operator new reaches malloc
// through libstdc++, and Eigen's dynamic matrices call malloc directly (counting operator new
// alone would miss every Eigen temporary). Counters are process-wide relaxed atomics: measure
// single-threaded code only. The tests that check a hot path allocates nothing and
// `formbench bench` (its allocation section) both count with it.
//
// The functions below are weak: in an executable without the hooks (a sanitizer build, whose
// runtime owns malloc, or a formbench binary built without FORMBENCH_BENCH_COUNT_ALLOCATIONS)
// their address is null and allocation_counter_linked() is false, so everything links either way.
#include <cstdint>
#include <stdexcept>

extern "C" {
/// Allocating calls (malloc, calloc, realloc, posix_memalign, aligned_alloc, memalign) so far.
__attribute__((weak)) std::uint64_t formbench_allocation_calls() noexcept;
/// Bytes requested by those calls so far.
__attribute__((weak)) std::uint64_t formbench_allocation_bytes() noexcept;
}

namespace formbench {

/// True when the counting allocator is linked into this executable.
inline bool allocation_counter_linked() { return &formbench_allocation_calls != nullptr; }

struct AllocationTally {
  std::uint64_t calls = 0;
  std::uint64_t bytes = 0;
};

/// The counters now. Throws std::logic_error when the counting allocator is not linked.
inline AllocationTally allocation_tally() {
  if (!allocation_counter_linked())
    throw std::logic_error(
        "allocation counting needs the counting allocator (link formbench::allocation_hooks, or "
        "configure with -DFORMBENCH_BENCH_COUNT_ALLOCATIONS=ON)");
  return {formbench_allocation_calls(), formbench_allocation_bytes()};
}

/// Allocating calls made since construction (a scope that must not allocate). Throws
/// std::logic_error when the counting allocator is not linked.
class AllocationCounter {
 public:
  AllocationCounter() : start_(allocation_tally().calls) {}
  std::uint64_t calls() const { return allocation_tally().calls - start_; }

 private:
  std::uint64_t start_;
};

}  // namespace formbench
