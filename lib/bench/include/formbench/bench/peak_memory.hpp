#pragma once
// Peak resident memory of this process. Linux keeps the high-water mark VmHWM in
// /proc/self/status; writing "5" to /proc/self/clear_refs (Linux >= 4.0) resets it to the current
// resident size, so the peak of one phase (an experiment) can be read without a child process.
#include <cstdint>

namespace formbench {

/// VmHWM [bytes]; getrusage's ru_maxrss (the lifetime peak) when /proc is unreadable.
std::uint64_t peak_rss_bytes();
/// VmRSS [bytes]; 0 when /proc is unreadable.
std::uint64_t current_rss_bytes();
/// Reset the high-water mark to the current resident size. False when the kernel refused, in
/// which case peak_rss_bytes() keeps reporting the lifetime peak.
bool reset_peak_rss();

}  // namespace formbench
