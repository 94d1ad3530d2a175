#include "formbench/core/value_range.hpp"

#include <charconv>
#include <cmath>

namespace formbench {

std::string format_value(double value) {
  char text[64];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;
  return std::string(text, end);
}

bool ValueRange::has_low() const { return std::isfinite(low); }
bool ValueRange::has_high() const { return std::isfinite(high); }

bool ValueRange::contains(double value) const {
  if (!std::isfinite(value)) return false;
  if (low_open ? !(value > low) : !(value >= low)) return false;
  return high_open ? value < high : value <= high;
}

std::string ValueRange::describe() const {
  if (has_low() && has_high())
    return "in " + std::string(low_open ? "(" : "[") + format_value(low) + ", " + format_value(high) +
           (high_open ? ")" : "]");
  if (has_low()) return (low_open ? "> " : ">= ") + format_value(low);
  if (has_high()) return (high_open ? "< " : "<= ") + format_value(high);
  return "";
}

std::string ValueRange::violation(double value) const {
  const std::string range = describe();
  std::string text;
  if (!std::isfinite(value))
    text = "must be a finite number" + (range.empty() ? "" : " " + range);
  else
    text = (has_low() && has_high() ? "must lie " : "must be ") + range;
  if (why) text += std::string(" (") + why + ")";
  return text + ", got " + format_value(value);
}

}  // namespace formbench
