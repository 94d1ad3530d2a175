#pragma once
// Enum names, one table per enum. An enum lists its names once, next to itself:
//
//   enum class ZeroRule { kResolutionFloor, kLowestPositive };
//   inline std::span<const EnumChoice<ZeroRule>> enum_choices(ZeroRule) {
//     static constexpr EnumChoice<ZeroRule> kChoices[] = {{ZeroRule::kResolutionFloor, "resolution_floor"},
//                                                         {ZeroRule::kLowestPositive, "lowest_positive"}};
//     return kChoices;
//   }
//
// and these templates print and parse it wherever the name appears: YAML fields (fields.hpp),
// command-line flags, run records and tables. An unknown name is an error listing the names.
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "formbench/core/join.hpp"

namespace formbench {

template <class E>
struct EnumChoice {
  E value;
  const char* name;
};

/// An enum with a name table: `std::span<const EnumChoice<E>> enum_choices(E)` found by ADL.
template <class E>
concept ChoiceEnum = std::is_enum_v<E> && requires(E e) {
  { enum_choices(e) } -> std::convertible_to<std::span<const EnumChoice<E>>>;
};

/// The name of `value`.
template <ChoiceEnum E>
const char* to_string(E value) {
  for (const EnumChoice<E>& c : enum_choices(value))
    if (c.value == value) return c.name;
  throw std::logic_error("enum value without a name");
}

/// The value named `name`, or nullopt when there is none.
template <ChoiceEnum E>
std::optional<E> enum_from_string(std::string_view name) {
  for (const EnumChoice<E>& c : enum_choices(E{}))
    if (name == c.name) return c.value;
  return std::nullopt;
}

/// Every name of E, in the table's order.
template <ChoiceEnum E>
std::vector<std::string> enum_names() {
  std::vector<std::string> names;
  for (const EnumChoice<E>& c : enum_choices(E{})) names.emplace_back(c.name);
  return names;
}

/// The value named `name`; std::invalid_argument "unknown <what> '<name>' (known: a, b)" when
/// there is none (the wording of YamlReader::choice).
template <ChoiceEnum E>
E parse_enum(std::string_view name, std::string_view what) {
  if (const std::optional<E> value = enum_from_string<E>(name)) return *value;
  throw std::invalid_argument("unknown " + std::string(what) + " '" + std::string(name) +
                              "' (known: " + join(enum_names<E>()) + ")");
}

}  // namespace formbench
