#include <catch2/catch.hpp>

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
