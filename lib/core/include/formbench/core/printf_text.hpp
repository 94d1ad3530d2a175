#pragma once
// printf_text: a printf format filled in as a std::string, the one way formbench writes a number
// at a chosen precision ("%.17g" in runs.csv, "%.3g" on a plot's ticks) outside its hot loops.
#include <string>

namespace formbench {

/// std::snprintf(format, ...) as a string of whatever length it needs; the compiler checks the
/// arguments against the format as it does printf's.
[[gnu::format(printf, 1, 2)]] std::string printf_text(const char* format, ...);

}  // namespace formbench
