#pragma once
// Test helper: counts heap allocations, to check that hot paths (per simulation step) do not
// allocate. It interposes glibc's malloc family (Eigen allocates with malloc, operator new calls
// malloc), so it sees every allocation of the process. Under AddressSanitizer, which owns malloc
// itself, counting is off and available() is false.
#include <cstddef>

namespace formbench_test {

bool allocation_counting_available();
std::size_t allocation_count();

/// Allocations since construction.
class AllocationCounter {
 public:
  AllocationCounter() : start_(allocation_count()) {}
  std::size_t allocations() const { return allocation_count() - start_; }

 private:
  std::size_t start_;
};

}  // namespace formbench_test
