// The one enum-name facility (enum_names.hpp) and join (join.hpp), on an enum of the test's own.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "formbench/core/enum_names.hpp"
#include "formbench/core/join.hpp"

namespace formbench {
namespace {
enum class Colour { kRed, kDeepBlue };
inline std::span<const EnumChoice<Colour>> enum_choices(Colour) {
  static constexpr EnumChoice<Colour> kChoices[] = {{Colour::kRed, "red"}, {Colour::kDeepBlue, "deep_blue"}};
  return kChoices;
}
}  // namespace

TEST_CASE("an enum's name table prints and parses it", "[core][enum_names]") {
  CHECK(std::string(to_string(Colour::kDeepBlue)) == "deep_blue");
  CHECK(enum_from_string<Colour>("red") == Colour::kRed);
  CHECK_FALSE(enum_from_string<Colour>("Red").has_value());
  CHECK(enum_names<Colour>() == std::vector<std::string>{"red", "deep_blue"});
  for (const std::string& name : enum_names<Colour>()) CHECK(to_string(parse_enum<Colour>(name, "colour")) == name);
  CHECK_THROWS_WITH(parse_enum<Colour>("green", "colour"), "unknown colour 'green' (known: red, deep_blue)");
}

TEST_CASE("join puts the separator between items only", "[core][enum_names]") {
  CHECK(join(std::vector<std::string>{}) == "");
  CHECK(join(std::vector<std::string>{"a"}) == "a");
  CHECK(join(std::vector<std::string>{"a", "b", "c"}) == "a, b, c");
  CHECK(join(std::vector<const char*>{"x", "y"}, "|") == "x|y");
  const std::vector<int> numbers{1, 22, 333};
  CHECK(join(numbers, ",", [](int n) { return std::to_string(n); }) == "1,22,333");
}

}  // namespace formbench
