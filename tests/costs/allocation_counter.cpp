// Definitions for allocation_counter.hpp: malloc interposition through glibc's __libc_* entry
// points. Link into exactly one translation unit per test executable.
#include "allocation_counter.hpp"

#include <atomic>
#include <cerrno>
#include <cstdlib>

#if defined(__SANITIZE_ADDRESS__)
#define FORMBENCH_TEST_COUNT_ALLOCATIONS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FORMBENCH_TEST_COUNT_ALLOCATIONS 0
#endif
#endif
#ifndef FORMBENCH_TEST_COUNT_ALLOCATIONS
#if defined(__GLIBC__) || defined(__linux__)
#define FORMBENCH_TEST_COUNT_ALLOCATIONS 1
#else
#define FORMBENCH_TEST_COUNT_ALLOCATIONS 0
#endif
#endif

namespace {
std::atomic<std::size_t> g_allocations{0};
}

namespace formbench_test {
bool allocation_counting_available() { return FORMBENCH_TEST_COUNT_ALLOCATIONS != 0; }
std::size_t allocation_count() { return g_allocations.load(std::memory_order_relaxed); }
}  // namespace formbench_test

#if FORMBENCH_TEST_COUNT_ALLOCATIONS
extern "C" {
void* __libc_malloc(std::size_t size) noexcept;
void* __libc_calloc(std::size_t count, std::size_t size) noexcept;
void* __libc_realloc(void* pointer, std::size_t size) noexcept;
void* __libc_memalign(std::size_t alignment, std::size_t size) noexcept;
void __libc_free(void* pointer) noexcept;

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
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  void* pointer = __libc_memalign(alignment, size);
  if (pointer == nullptr) return ENOMEM;
  *out = pointer;
  return 0;
}
void free(void* pointer) noexcept { __libc_free(pointer); }
}
#endif
