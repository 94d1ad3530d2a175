#pragma once
// Who and when, as the manifest and the folder lock record them: this machine's host name and
// the current UTC time in ISO 8601 (seconds).
#include <unistd.h>

#include <ctime>
#include <string>

namespace formbench {

inline std::string this_host() {
  char buf[256] = {0};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

inline std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace formbench
