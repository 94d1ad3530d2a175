#pragma once
// Counts heap allocations (malloc, calloc, realloc; operator new goes through malloc) made by the
// calling process while a scope is open, so tests can assert that a hot path allocates nothing.
// The counter replaces glibc's malloc family by symbol interposition in the test executable; it
// is unavailable under AddressSanitizer, which owns malloc itself.
#include <cstddef>

namespace formbench::test {

/// False when this build cannot count (sanitizer builds): callers skip their assertion then.
bool allocation_counting_available();

class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  /// Allocations since construction.
  std::size_t count() const;

 private:
  std::size_t start_;
};

}  // namespace formbench::test
