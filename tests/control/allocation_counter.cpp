#include "allocation_counter.hpp"

#include <atomic>


#if defined(__SANITIZE_ADDRESS__)
#define FORMBENCH_COUNT_ALLOCATIONS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FORMBENCH_COUNT_ALLOCATIONS 0
#endif
#endif
#if !defined(FORMBENCH_COUNT_ALLOCATIONS) && defined(__GLIBC__)
#define FORMBENCH_COUNT_ALLOCATIONS 1
#endif
#if !defined(FORMBENCH_COUNT_ALLOCATIONS)
#define FORMBENCH_COUNT_ALLOCATIONS 0
#endif

namespace {
std::atomic<std::size_t> g_allocations{0};
}  // namespace

#if FORMBENCH_COUNT_ALLOCATIONS
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);

void* malloc(std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(pointer, size);
}
}
#endif

namespace formbench::test {

bool allocation_counting_available() { return FORMBENCH_COUNT_ALLOCATIONS != 0; }

AllocationCounter::AllocationCounter() : start_(g_allocations.load()) {}
AllocationCounter::~AllocationCounter() = default;
std::size_t AllocationCounter::count() const { return g_allocations.load() - start_; }

}  // namespace formbench::test
