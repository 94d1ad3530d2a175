#pragma once
// parallel_for: body(0..n-1) on up to `threads` threads, each index exactly once. Results must
// go to per-index slots, so the outcome is the same whatever the thread count (determinism rule).
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace formbench {

/// `threads` <= 0: one per hardware thread. The first exception thrown by a body is rethrown
/// after every thread has stopped (the remaining indices are skipped). Once `cancel` (when given)
/// is set, no index starts (the bodies running finish).
template <class Body>
void parallel_for(std::size_t n, int threads, Body&& body, const std::atomic<bool>* cancel = nullptr) {
  auto cancelled = [cancel] { return cancel && cancel->load(); };
  std::size_t workers = threads > 0 ? static_cast<std::size_t>(threads)
                                    : std::max(1u, std::thread::hardware_concurrency());
  workers = std::min(workers, n);
  if (workers <= 1) {
    for (std::size_t i = 0; i < n && !cancelled(); ++i) body(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr first;
  std::mutex guard;
  auto work = [&] {
    for (std::size_t i; !stop.load(std::memory_order_relaxed) && !cancelled() && (i = next.fetch_add(1)) < n;) {
      try {
        body(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(guard);
        if (!first) first = std::current_exception();
        stop = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (first) std::rethrow_exception(first);
}

}  // namespace formbench
