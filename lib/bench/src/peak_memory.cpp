#include "formbench/bench/peak_memory.hpp"

#include <sys/resource.h>

#include <fstream>
#include <string>

namespace formbench {
namespace {

/// The "<key>: <n> kB" line of /proc/self/status in bytes, or 0.
std::uint64_t status_kib_field(const std::string& key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key + ":", 0) != 0) continue;
    try {
      return static_cast<std::uint64_t>(std::stoull(line.substr(key.size() + 1))) * 1024u;
    } catch (const std::exception&) {
      return 0;
    }
  }
  return 0;
}

}  // namespace

std::uint64_t peak_rss_bytes() {
  if (const std::uint64_t hwm = status_kib_field("VmHWM")) return hwm;
  struct rusage usage {};
  if (::getrusage(RUSAGE_SELF, &usage) != 0) return 0;
  return static_cast<std::uint64_t>(usage.ru_maxrss) * 1024u;  // Linux reports kilobytes
}

std::uint64_t current_rss_bytes() { return status_kib_field("VmRSS"); }

bool reset_peak_rss() {
  std::ofstream out("/proc/self/clear_refs");
  if (!out) return false;
  out << "5";
  out.flush();
  return static_cast<bool>(out);
}

}  // namespace formbench
