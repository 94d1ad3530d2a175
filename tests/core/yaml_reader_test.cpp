#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "formbench/core/yaml_reader.hpp"

using namespace formbench;

namespace {
YamlReader reader(const std::string& text) { return YamlReader(YAML::Load(text), "cfg.yaml"); }
}  // namespace

TEST_CASE("YamlReader reads values, fills defaults and records the resolved config", "[core][yaml]") {
  auto r = reader("a: 1.5\nb: 3\nc: true\nd: hello\ne: [1, 2]\nsub: {x: 2}\n");
  CHECK(r.number("a") == 1.5);
  CHECK(r.integer("b", 0, 10) == 3);
  CHECK(r.boolean("c"));
  CHECK(r.string("d") == "hello");
  CHECK(r.numbers("e", 2) == std::vector<double>{1, 2});
  CHECK(r.number("missing", 7.0) == 7.0);
  auto sub = r.child("sub");
  CHECK(sub.number("x") == 2);
  CHECK(sub.number("y", 4.0) == 4.0);
  sub.finish();
  r.finish();
  const auto& j = r.resolved();
  CHECK(j["a"] == 1.5);
  CHECK(j["missing"] == 7.0);
  CHECK(j["sub"]["y"] == 4.0);
}

TEST_CASE("YamlReader errors name file, line, column and field", "[core][yaml]") {
  auto r = reader("a: 1\nb: x\nc: .nan\nd: 99\nsub:\n  typo: 1\n");
  CHECK_THROWS_WITH(r.number("b"), "cfg.yaml:2:4: field 'b': expected a number, got 'x'");
  CHECK_THROWS_WITH(r.number("c"), Catch::Contains("field 'c': must be a finite number"));
  CHECK_THROWS_WITH(r.integer("d", 0, 10), Catch::Contains("must lie in [0, 10], got 99"));
  CHECK_THROWS_WITH(r.number("nope"), Catch::Contains("field 'nope': missing required number"));
  CHECK_THROWS_WITH(r.choice("a", {"x", "y"}), Catch::Contains("unknown value '1' (known: x, y)"));
  auto sub = r.child("sub");
  CHECK_THROWS_WITH(sub.finish(), "cfg.yaml:6:3: field 'sub.typo': unknown key (known keys here: )");
}

TEST_CASE("overrides set nested values and are located as --set", "[core][yaml]") {
  YAML::Node root = YAML::Load("planner: {adam: {iterations: 10}}\ntrials: 5\n");
  apply_yaml_override(root, "planner.adam.iterations", "50");
  apply_yaml_override(root, "trials", "20");
  apply_yaml_override(root, "new.deep.key", "[1, 2]");
  CHECK(root["planner"]["adam"]["iterations"].as<int>() == 50);
  CHECK(root["trials"].as<int>() == 20);
  CHECK(root["new"]["deep"]["key"].size() == 2);
  auto overridden = std::make_shared<std::set<std::string>>(std::set<std::string>{"trials"});
  YamlReader r(YAML::Load("trials: abc\n"), "exp.yaml", "", overridden);
  CHECK_THROWS_WITH(r.integer("trials", 1, 100), Catch::StartsWith("--set trials: field 'trials'"));
  CHECK_THROWS_AS(apply_yaml_override(root, "trials.x", "1"), InputError);
  CHECK_THROWS_AS(apply_yaml_override(root, "", "1"), InputError);
}

TEST_CASE("load_yaml_file rejects missing, directory and syntax errors", "[core][yaml]") {
  CHECK_THROWS_WITH(load_yaml_file("/nonexistent.yaml"), Catch::Contains("does not exist"));
  CHECK_THROWS_WITH(load_yaml_file("/tmp"), Catch::Contains("is a directory"));
}

namespace {
/// load_yaml_file on `text` written to a temporary file; the error message, or "" when it loads.
std::string load_error(const std::string& text) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / "formbench-yaml-check.yaml";
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
  try {
    load_yaml_file(p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("the UTF-8 check follows RFC 3629", "[core][yaml]") {
  const std::size_t ok = std::string_view::npos;
  CHECK(invalid_utf8_offset("") == ok);
  CHECK(invalid_utf8_offset("plain ascii") == ok);
  CHECK(invalid_utf8_offset("\xC3\xA9t\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80") == ok);  // é, €, an emoji
  CHECK(invalid_utf8_offset("\xF4\x8F\xBF\xBF") == ok);                                   // U+10FFFF
  CHECK(invalid_utf8_offset("ab\xFF") == 2);                // never a UTF-8 byte
  CHECK(invalid_utf8_offset("a\xC0\xAF") == 1);             // overlong '/'
  CHECK(invalid_utf8_offset("\xE0\x80\xAF") == 0);          // overlong, 3 bytes
  CHECK(invalid_utf8_offset("\xED\xA0\x80") == 0);          // UTF-16 surrogate U+D800
  CHECK(invalid_utf8_offset("\xF4\x90\x80\x80") == 0);      // above U+10FFFF
  CHECK(invalid_utf8_offset("x\xE2\x82") == 1);             // cut short
  CHECK(invalid_utf8_offset("\x80") == 0);                  // a lone continuation byte
  CHECK(invalid_utf8_offset("\xC3\x28") == 0);              // bad continuation
}

TEST_CASE("load_yaml_file refuses duplicate and list keys, non-UTF-8 text and alias cycles and bombs",
          "[core][yaml]") {
  CHECK(load_error("a: 1\nb: {c: 2}\n").empty());
  CHECK(load_error("a: &x [1, 2]\nb: *x\nc: *x\n").empty());  // aliases as such are fine
  CHECK_THAT(load_error("a: 1\nb: {c: 2, c: 3}\n"),
             Catch::Contains(":2:11: field 'b.c': duplicate key (first given at line 2)"));
  CHECK_THAT(load_error("a: 1\n? [k]\n: 2\n"), Catch::Contains(":2:3: a key must be a plain name"));
  CHECK_THAT(load_error("name: \"bad\xFF\"\n"), Catch::Contains("field 'name': text is not valid UTF-8"));
  CHECK_THAT(load_error("a: &x [1, *x]\n"), Catch::Contains("field 'a[1]': an alias refers to a node that contains it"));
  // Ten times ten times ... : 10^8 values once expanded, from a few hundred bytes.
  std::string bomb = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level <= 8; ++level) {
    const std::string prev = "*a" + std::to_string(level - 1);
    bomb += "a" + std::to_string(level) + ": &a" + std::to_string(level) + " [";
    for (int k = 0; k < 10; ++k) bomb += prev + (k < 9 ? ", " : "]\n");
  }
  CHECK_THAT(load_error(bomb), Catch::Contains("once its aliases are expanded"));
}

TEST_CASE("override values get the same key and text checks", "[core][yaml]") {
  YAML::Node root = YAML::Load("controller: {gain_per_s: 1}\n");
  CHECK_THROWS_WITH(apply_yaml_override(root, "controller", "{[a]: 1}"),
                    Catch::Contains("field 'controller': a key must be a plain name"));
  CHECK_THROWS_WITH(apply_yaml_override(root, "controller", "{\"g\": 1, \"g\": 2}"),
                    Catch::Contains("field 'controller.g': duplicate key"));
  CHECK_THROWS_WITH(apply_yaml_override(root, "controller.gain_per_s", "\xFF"),
                    Catch::Contains("not valid UTF-8"));
  CHECK(root["controller"]["gain_per_s"].as<int>() == 1);  // nothing was applied
}

TEST_CASE("a section check points at the --set override of the field it names, and only that one",
          "[core][yaml]") {
  auto overridden = std::make_shared<std::set<std::string>>(
      std::set<std::string>{"aw.fit", "aw.forgetting", "aw.gain_per_s"});
  YamlReader r(YAML::Load("aw:\n  fit: scaled\n"), "m.yaml", "", overridden);
  const YamlReader aw = r.child("aw");
  CHECK_THROWS_WITH(aw.fail_section("lyapunov controller: gain_per_s must be > 0"),
                    Catch::StartsWith("--set aw.gain_per_s: field 'aw.gain_per_s'"));
  // "fit" is in the prefix and "forgetting" is only a prefix of the field: the file's section.
  CHECK_THROWS_WITH(aw.fail_section("weight fit: min_scale must be > 0"), Catch::StartsWith("m.yaml:2:3: field 'aw'"));
  CHECK_THROWS_WITH(aw.fail_section("forgetting_range must satisfy low <= high"),
                    Catch::StartsWith("m.yaml:2:3: field 'aw'"));
}
