#pragma once
// join: items written one after another with a separator between them, the one way formbench
// lists names in a message ("unknown true cost 'x' (known: protection, obstacle)").
#include <ranges>
#include <string>
#include <string_view>

namespace formbench {

/// join({"a", "b", "c"}, ", ") == "a, b, c"; items are anything a std::string_view is made from.
template <std::ranges::input_range Range>
std::string join(const Range& items, std::string_view separator = ", ") {
  std::string out;
  bool first = true;
  for (const auto& item : items) {
    if (!first) out += separator;
    out += std::string_view(item);
    first = false;
  }
  return out;
}

/// The same with each item made text by `text_of` first: join(methods, ", ", &name_of).
template <std::ranges::input_range Range, class TextOf>
std::string join(const Range& items, std::string_view separator, TextOf text_of) {
  std::string out;
  bool first = true;
  for (const auto& item : items) {
    if (!first) out += separator;
    out += text_of(item);
    first = false;
  }
  return out;
}

}  // namespace formbench
