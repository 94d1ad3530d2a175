#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include <array>
#include <cmath>
#include <limits>

#include "formbench/core/fields.hpp"
#include "formbench/core/yaml_reader.hpp"

using namespace formbench;

namespace {
YamlReader reader(const std::string& text) { return YamlReader(YAML::Load(text), "cfg.yaml"); }

/// A field list with ranges of every kind the reader checks.
struct RangedConfig {
  double gain = 1;
  int count = 2;
  std::array<double, 2> band{0.1, 0.2};
  template <class Archive>
  void serialize(Archive& a) {
    a.field("gain", gain, kPositive);
    a.field("count", count, ValueRange::between(1, 10));
    a.field("band", band, ValueRange::above(0).at_most(1));
  }
};
}  // namespace

TEST_CASE("YamlReader reads values and fills defaults", "[core][yaml]") {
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

TEST_CASE("a validate() error points at the key it names: its --set override, its line, or the section",
          "[core][yaml]") {
  auto overridden = std::make_shared<std::set<std::string>>(
      std::set<std::string>{"aw.fit", "aw.forgetting", "aw.inner.k"});
  YamlReader r(YAML::Load("aw:\n  fit: scaled\n  tau_c: 1\n  inner:\n    k: 3\n    h: 4\n  list: [{a: 1}, {a: 2}]\n"),
               "m.yaml", "", overridden);
  const YamlReader aw = r.child("aw");
  // One key: its override, else its line, else (not in the file) the section.
  CHECK_THROWS_WITH(aw.fail(FieldError("fit", "must be simplex")), "--set aw.fit: field 'aw.fit': must be simplex");
  CHECK_THROWS_WITH(aw.fail(FieldError("tau_c", "must be >= 0, got -1")), "m.yaml:3:10: field 'aw.tau_c': must be >= 0, got -1");
  CHECK_THROWS_WITH(aw.fail(FieldError("tau_e", "must be > 0")), "m.yaml:2:3: field 'aw.tau_e': must be > 0");
  // A key below the section, by its path.
  CHECK_THROWS_WITH(aw.fail(FieldError("inner.h", "x")), Catch::StartsWith("m.yaml:6:8: field 'aw.inner.h'"));
  CHECK_THROWS_WITH(aw.fail(FieldError("inner.k", "x")), Catch::StartsWith("--set aw.inner.k: field 'aw.inner.k'"));
  CHECK_THROWS_WITH(aw.fail(FieldError("list[1].a", "x")), Catch::StartsWith("m.yaml:7:22: field 'aw.list[1].a'"));
  CHECK_THROWS_WITH(aw.fail(FieldError("list[5].a", "x")), Catch::StartsWith("m.yaml:2:3: field 'aw.list[5].a'"));
  // Several keys: the one given by --set, whichever position it has; else the first in the file.
  CHECK_THROWS_WITH(aw.fail(FieldError(std::vector<std::string>{"inner.h", "inner.k"}, "h 4 must be below k 3")),
                    "--set aw.inner.k: field 'aw.inner.k': h 4 must be below k 3");
  CHECK_THROWS_WITH(aw.fail(FieldError(std::vector<std::string>{"tau_e", "tau_c"}, "tau_e must exceed tau_c")),
                    Catch::StartsWith("m.yaml:3:10: field 'aw.tau_c'"));
  // A prefix of a key is not the key: "forgetting" is overridden, "forgetting_range" is not.
  CHECK_THROWS_WITH(aw.fail(FieldError("forgetting_range", "x")), Catch::StartsWith("m.yaml:2:3: field 'aw.forgetting_range'"));
}

TEST_CASE("FieldError names keys relative to the struct and takes the holder's prefix", "[core][yaml]") {
  const FieldError one("learning_rate", "must be > 0, got 0");
  CHECK(std::string(one.what()) == "learning_rate must be > 0, got 0");
  CHECK(std::string(one.within("adam").what()) == "adam.learning_rate must be > 0, got 0");
  CHECK(one.within("basis[2]").keys() == std::vector<std::string>{"basis[2].learning_rate"});
  CHECK(one.within("adam").reason() == "must be > 0, got 0");
  const FieldError two(std::vector<std::string>{"cutoff_width_m", "radius_m"}, "cutoff_width_m 0.3 must be below radius_m 0.2");
  CHECK(std::string(two.within("neighbours").what()) == "cutoff_width_m 0.3 must be below radius_m 0.2");
  CHECK(two.within("neighbours").keys() == std::vector<std::string>{"neighbours.cutoff_width_m", "neighbours.radius_m"});
}

TEST_CASE("value ranges say what they accept in the words of the error", "[core][yaml]") {
  CHECK(kPositive.violation(-1) == "must be > 0, got -1");
  CHECK(kNonNegative.violation(-0.5) == "must be >= 0, got -0.5");
  CHECK(ValueRange::at_least(0).below(1).violation(1) == "must lie in [0, 1), got 1");
  CHECK(ValueRange::above(0).at_most(1).violation(0) == "must lie in (0, 1], got 0");
  CHECK(ValueRange::between(-1, 1).because("a cosine").violation(2) == "must lie in [-1, 1] (a cosine), got 2");
  CHECK(ValueRange{}.at_most(3).violation(4) == "must be <= 3, got 4");
  CHECK(kPositive.violation(std::numeric_limits<double>::infinity()) == "must be a finite number > 0, got inf");
  CHECK(ValueRange{}.violation(std::nan("")) == "must be a finite number, got nan");
  CHECK(ValueRange::above(0).below(1).contains(0.5));
  CHECK_FALSE(ValueRange::above(0).below(1).contains(0));
  CHECK_FALSE(ValueRange::above(0).below(1).contains(1));
  CHECK(ValueRange::between(0, 1).contains(0));
  CHECK(ValueRange::between(0, 1).contains(1));
  CHECK_FALSE(ValueRange{}.contains(std::numeric_limits<double>::infinity()));
  CHECK(format_value(0.1) == "0.1");
  CHECK(format_value(-5) == "-5");
  CHECK(format_value(1e-8) == "1e-08");
}

TEST_CASE("a field list's range is checked where the value is read", "[core][yaml]") {
  auto error = [](const std::string& text, const std::vector<std::pair<std::string, std::string>>& sets = {}) {
    YAML::Node root = YAML::Load(text);
    auto overridden = std::make_shared<std::set<std::string>>();
    for (const auto& [k, v] : sets) overridden->insert(apply_yaml_override(root, k, v));
    YamlReader r(root, "c.yaml", "", overridden);
    RangedConfig c;
    try {
      FieldReader::read_into(r, c);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(error("gain: 2\ncount: 3\nband: [0.5, 1]\n") == "no error");
  CHECK(error("gain: 0\n") == "c.yaml:1:7: field 'gain': must be > 0, got 0");
  CHECK(error("count: 11\n") == "c.yaml:1:8: field 'count': must lie in [1, 10], got 11");
  CHECK(error("band: [0.5, 0]\n") == "c.yaml:1:13: field 'band[1]': must lie in (0, 1], got 0");
  CHECK(error("gain: 1\n", {{"gain", "-3"}}) == "--set gain: field 'gain': must be > 0, got -3");
  CHECK(error("{}", {{"band", "[2, 0.5]"}}) == "--set band: field 'band[0]': must lie in (0, 1], got 2");
  // A struct built in code: validate()'s check_fields says the same, by the key.
  RangedConfig c;
  c.count = 0;
  CHECK_THROWS_WITH(check_fields(c), "count must lie in [1, 10], got 0");
  c = RangedConfig{};
  c.band[1] = 3;
  CHECK_THROWS_WITH(check_fields(c), "band[1] must lie in (0, 1], got 3");
}

TEST_CASE("a key log records what each reader read, with the ranges it checked", "[core][yaml]") {
  YamlReader r(YAML::Load("a: 1\ns: {b: 2, l: [1, 2]}\n"), "k.yaml");
  KeyLog log;
  r.number_in("a", 0, 5);
  YamlReader s = r.child("s");
  s.integer("b", 0, 9);
  s.numbers("l", 2, std::nullopt, kPositive);
  r.string("absent", "default");
  REQUIRE(log.keys().size() == 5);
  CHECK(log.keys()[0].path == "a");
  CHECK(log.keys()[0].file == "k.yaml");
  REQUIRE(log.keys()[0].ranges.size() == 1);
  CHECK(log.keys()[0].ranges[0].high == 5);
  CHECK(log.keys()[1].path == "s");
  CHECK(log.keys()[2].path == "s.b");
  CHECK(log.keys()[3].path == "s.l");
  CHECK(log.keys()[3].list_size == 2);
  CHECK(log.keys()[4].path == "absent");
  {
    KeyLog inner;  // a nested log takes over, then gives back
    r.boolean("flag", true);
    CHECK(inner.keys().size() == 1);
  }
  CHECK(KeyLog::active() == &log);
  CHECK(log.keys().size() == 5);
}

TEST_CASE("overrides select list elements by index and by name and return the index form",
          "[core][yaml]") {
  YAML::Node root = YAML::Load(
      "planner:\n  basis:\n    - {name: proximity}\n    - {name: protection}\n"
      "    - {name: obstacle, zeta_per_m2: 10}\nfiles: [a.yaml, b.yaml]\n");
  CHECK(apply_yaml_override(root, "planner.basis[2].zeta_per_m2", "25") == "planner.basis[2].zeta_per_m2");
  CHECK(root["planner"]["basis"][2]["zeta_per_m2"].as<int>() == 25);
  CHECK(apply_yaml_override(root, "planner.basis[protection].neighbours.kind", "within_radius") ==
        "planner.basis[1].neighbours.kind");
  CHECK(root["planner"]["basis"][1]["neighbours"]["kind"].as<std::string>() == "within_radius");
  CHECK(root["planner"]["basis"][1]["name"].as<std::string>() == "protection");  // the rest stays
  CHECK(apply_yaml_override(root, "planner.basis[0]", "{name: agent_avoidance}") == "planner.basis[0]");
  CHECK(root["planner"]["basis"][0]["name"].as<std::string>() == "agent_avoidance");
  CHECK(apply_yaml_override(root, "files[1]", "c.yaml") == "files[1]");
  CHECK(root["files"][1].as<std::string>() == "c.yaml");
  CHECK(root["planner"]["basis"].size() == 3);
  CHECK(root["files"].size() == 2);
  // Plain paths come back unchanged.
  CHECK(apply_yaml_override(root, "planner.adam.iterations", "5") == "planner.adam.iterations");
}

TEST_CASE("a bad list selector is an input error listing what exists and changes nothing",
          "[core][yaml]") {
  const std::string text = "planner:\n  basis:\n    - {name: proximity}\n    - {name: protection}\n"
                           "  adam: {iterations: 3}\nfiles: [a.yaml]\ntwins: [{name: x}, {name: x}]\n";
  YAML::Node root = YAML::Load(text);
  const std::string before = YAML::Dump(root);
  auto error = [&](const std::string& path) {
    try {
      apply_yaml_override(root, path, "1");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    FAIL("expected an InputError for " << path);
    return std::string();
  };
  CHECK(error("planner.basis[2].zeta_per_m2") ==
        "<command line>: field 'planner.basis[2].zeta_per_m2': index 2 is out of range: "
        "'planner.basis' has 2 element(s) (indices 0 to 1)");
  CHECK(error("planner.basis[obstacle].zeta_per_m2") ==
        "<command line>: field 'planner.basis[obstacle].zeta_per_m2': no element of 'planner.basis' is "
        "named 'obstacle' (elements: proximity, protection)");
  CHECK_THAT(error("files[a.yaml]"), Catch::Contains("(elements: [0] has no name)"));
  CHECK_THAT(error("twins[x].y"), Catch::Contains("2 elements of 'twins' are named 'x' (indices 0 and 1)"));
  CHECK_THAT(error("planner.adam[0]"), Catch::Contains("'planner.adam' is a map, not a list"));
  CHECK_THAT(error("planner.missing[0].x"), Catch::Contains("'planner.missing' is not set"));
  CHECK_THAT(error("planner.basis.1.zeta_per_m2"),
             Catch::Contains("'planner.basis' is a list, not a map: select an element with [index] or [name]"));
  CHECK_THAT(error("planner.basis[1].name.x"), Catch::Contains("'planner.basis[1].name' is a value ('protection'), not a map"));
  for (const char* malformed : {"planner.basis[1", "planner.basis[]", "planner.basis]", "planner.basis[1]x",
                                "[1]", "planner..basis", "planner.basis[1].", "planner.basis[9999999999]"})
    CHECK_THAT(error(malformed), Catch::Contains("bad key path"));
  CHECK(YAML::Dump(root) == before);
}

TEST_CASE("an error inside a list element or map set by --set points at the override", "[core][yaml]") {
  YAML::Node root = YAML::Load("planner:\n  basis:\n    - {name: proximity}\n    - {name: protection}\n");
  auto overridden = std::make_shared<std::set<std::string>>();
  overridden->insert(apply_yaml_override(root, "planner.basis[protection].zeta_per_m2", "-1"));
  overridden->insert(apply_yaml_override(root, "planner.basis[0]", "{name: proximity, typo: 1}"));
  YamlReader r(root, "m.yaml", "", overridden);
  YamlReader planner = r.child("planner");
  std::vector<YamlReader> basis = planner.children("basis");
  REQUIRE(basis.size() == 2);
  // The value set at one field ...
  CHECK_THROWS_WITH(basis[1].number_in("zeta_per_m2", 0, 100),
                    Catch::StartsWith("--set planner.basis[1].zeta_per_m2: field 'planner.basis[1].zeta_per_m2'"));
  CHECK_THROWS_WITH(basis[1].fail(FieldError("zeta_per_m2", "must be > 0")),
                    Catch::StartsWith("--set planner.basis[1].zeta_per_m2: "));
  // ... a field of the file next to it still points at the file ...
  CHECK_THROWS_WITH(basis[1].fail("name", "x"), Catch::StartsWith("m.yaml:4:"));
  // ... and anything inside a whole element given by --set points at that override.
  basis[0].string("name");
  CHECK_THROWS_WITH(basis[0].finish(), Catch::StartsWith("--set planner.basis[0]: field 'planner.basis[0].typo': unknown key"));
  CHECK_THROWS_WITH(basis[0].fail(FieldError("", "something is wrong")), Catch::StartsWith("--set planner.basis[0]: "));
  // basis[1] is not inside an override of "planner.basis[1" + "0]" and the like: whole components only.
  auto other = std::make_shared<std::set<std::string>>(std::set<std::string>{"planner.bas", "planner.basis[10]"});
  YamlReader r2(root, "m.yaml", "", other);
  YamlReader p2 = r2.child("planner");
  CHECK_THROWS_WITH(p2.children("basis")[1].fail("name", "x"), Catch::StartsWith("m.yaml:4:"));
}
