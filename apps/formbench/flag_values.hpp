#pragma once
// Command-line values parsed from the flag's text, with errors naming the flag: unsigned integers
// (CLI11 converts "-1" or a number past 2^64 for an unsigned option into 18446744073709551615
// without a word) and enum names.
#include <charconv>
#include <cstdint>
#include <limits>
#include <string>
#include <system_error>

#include "formbench/core/enum_names.hpp"
#include "formbench/core/input_error.hpp"

namespace formbench::cli {

/// `text` as a decimal integer in [0, 2^64); InputError naming `flag` otherwise.
inline std::uint64_t parse_unsigned_flag(const std::string& flag, const std::string& text) {
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [stop, ec] = std::from_chars(text.data(), end, value);
  if (ec == std::errc::result_out_of_range)
    throw InputError({}, flag, "'" + text + "' is larger than " +
                                   std::to_string(std::numeric_limits<std::uint64_t>::max()));
  if (text.empty() || ec != std::errc() || stop != end)
    throw InputError({}, flag, "expected a non-negative integer, got '" + text + "'");
  return value;
}

/// `text` as a name of E (parse_enum); InputError naming `flag` and the known names otherwise.
template <ChoiceEnum E>
E parse_enum_flag(const std::string& flag, const std::string& text) {
  try {
    return parse_enum<E>(text, "value");
  } catch (const std::invalid_argument& e) {
    throw InputError({}, flag, e.what());
  }
}

}  // namespace formbench::cli
