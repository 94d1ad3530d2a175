#pragma once
// The counting allocator: src/allocation_hooks.cpp (target formbench::allocation_hooks) defines
// malloc, calloc, realloc, free, posix_memalign, aligned_alloc and memalign for the executable
// that links it (ELF symbol interposition, which glibc supports for replacing its allocator);
// each counts the call and forwards to glibc's own __libc_* entry point, so the heap is glibc's.
// Counting at the C level sees both kinds of heap use in formbench: operator new reaches malloc
// through libstdc++, and Eigen's dynamic matrices call malloc directly (counting operator new
// alone would miss every Eigen temporary). Counters are process-wide relaxed atomics: measure
// single-threaded code only.
//
// The functions below are weak: in an executable without the hooks their address is null and
// allocation_counter_linked() is false, so formbench_bench links either way.
#include <cstdint>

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
AllocationTally allocation_tally();

}  // namespace formbench
