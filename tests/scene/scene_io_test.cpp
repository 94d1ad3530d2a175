#include <catch2/catch.hpp>
#include <regex>

#include "formbench/core/input_error.hpp"
#include "formbench/scene/scene_io.hpp"
#include "scene_test_util.hpp"

using namespace formbench;

namespace {

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  REQUIRE(pos != std::string::npos);
  return text.replace(pos, from.size(), to);
}

/// Loads `text` and returns the InputError message (fails the test when loading succeeds).
std::string load_error(const std::string& text, const std::string& file_name) {
  const auto file = test::write_text(test::scratch_dir("scene") / file_name, text);
  try {
    load_scene(file);
  } catch (const InputError& e) {
    const std::string msg = e.what();
    CHECK(msg.find(file.string()) != std::string::npos);  // every message names the file
    CHECK(msg.find('\n') == std::string::npos);           // one line
    return msg;
  }
  FAIL("expected an InputError for " << file_name);
  return {};
}

}  // namespace

TEST_CASE("a valid scene loads with every field", "[scene]") {
  const auto file = test::write_text(test::scratch_dir("scene") / "ok.yaml", test::valid_scene_text());
  const Scene s = load_scene(file);
  CHECK(s.name == "env-test");
  CHECK(s.num_agents() == 4);
  CHECK(s.threats.size() == 2);
  CHECK(s.obstacles.size() == 1);
  CHECK(s.waypoints.size() == 3);
  CHECK(s.agents[1].y() == Approx(-0.25));
  CHECK(s.generator["seed"] == 17);
  CHECK(s.initial_poses().cols() == 5);
}

TEST_CASE("scene_to_yaml round-trips exactly", "[scene]") {
  const auto dir = test::scratch_dir("scene");
  const Scene a = load_scene(test::write_text(dir / "rt1.yaml", test::valid_scene_text()));
  Scene b = load_scene(test::write_text(dir / "rt2.yaml", scene_to_yaml(a)));
  CHECK(b.name == a.name);
  CHECK(b.description == a.description);
  CHECK(b.leader == a.leader);
  for (int i = 0; i < a.num_agents(); ++i) CHECK(b.agents[i] == a.agents[i]);
  CHECK(b.threats == a.threats);
  CHECK(b.obstacles == a.obstacles);
  CHECK(b.waypoints == a.waypoints);
  CHECK(b.generator == a.generator);
}

TEST_CASE("scene_to_yaml writes the generated environments byte for byte", "[scene]") {
  // Scene::serialize is the one field list of reading and writing: the committed environments,
  // written by `formbench env generate`, read and written again give the same text.
  const std::filesystem::path root = std::filesystem::path(FORMBENCH_SOURCE_DIR) / "environments";
  for (const char* name : {"env1", "env2", "env3", "env4", "tuning/tune1", "tuning/tune2",
                           "tuning/tune3", "tuning/tune4"}) {
    INFO(name);
    const std::filesystem::path file = root / (std::string(name) + ".yaml");
    std::ifstream in(file, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK(scene_to_yaml(load_scene(file)) == text);
  }
}

TEST_CASE("bad scene files name file, line and field", "[scene][bad-input]") {
  struct Case {
    const char* what;
    std::string text;
    std::string expect;  // regex the message must match
  };
  const std::string ok = test::valid_scene_text();
  const std::vector<Case> cases = {
      {"syntax error", replace_once(ok, "agents:", "agents: [unclosed"), "YAML syntax error"},
      {"unknown key", ok + "colour: red\n", "field 'colour': unknown key"},
      {"missing key", replace_once(ok, "name: env-test\n", ""), "field 'name': missing"},
      {"wrong type", replace_once(ok, "x_min: -1.6", "x_min: left"), "field 'arena.x_min': expected a number"},
      {"NaN", replace_once(ok, "[1.0, 0.5]", "[.nan, 0.5]"), "field 'threats\\[0\\]'"},
      {"inf", replace_once(ok, "pose: [0.0, 0.0, 0.0]", "pose: [.inf, 0.0, 0.0]"), "field 'leader.pose\\[0\\]': must be a finite"},
      {"outside arena", replace_once(ok, "[0.8, -0.6]", "[2.5, -0.6]"), "field 'obstacles\\[0\\]': obstacle .* outside the arena"},
      {"robot outside", replace_once(ok, "{pose: [0.25, 0.25, 0.0]}", "{pose: [0.25, 1.25, 0.0]}"), "field 'agents\\[0\\].pose': robot .* outside"},
      {"robots too close", replace_once(ok, "{pose: [0.25, -0.25, 0.0]}", "{pose: [0.25, 0.2, 0.0]}"), "field 'agents\\[1\\].pose': robot is .* closer than the safety radius"},
      {"no agents", replace_once(ok, "agents:\n  - {pose: [0.25, 0.25, 0.0]}\n  - {pose: [0.25, -0.25, 0.0]}\n  - {pose: [-0.25, -0.25, 0.0]}\n  - {pose: [-0.25, 0.25, 0.0]}", "agents: []"), "needs at least 1 agent"},
      {"no waypoints", replace_once(ok, "waypoints: [[1.0, 0.0], [0.0, 0.7], [-1.0, 0.0]]", "waypoints: []"), "field 'waypoints': needs at least 1"},
      {"pose too short", replace_once(ok, "pose: [0.0, 0.0, 0.0]", "pose: [0.0, 0.0]"), "field 'leader.pose': expected 3 numbers"},
      {"point not a pair", replace_once(ok, "[1.0, 0.5]", "[1.0, 0.5, 2.0]"), "field 'threats\\[0\\]': expected a point"},
      {"arena inverted", replace_once(ok, "x_max: 1.6", "x_max: -2.0"), "needs x_min < x_max"},
      {"unsafe name", replace_once(ok, "name: env-test", "name: ../evil"), "field 'name': must be a plain name"},
      {"empty file", "", "file is empty"},
      {"not a map", "- 1\n- 2\n", "top level must be a map"},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    const std::string msg = load_error(c.text, std::string("bad-") + std::to_string(&c - cases.data()) + ".yaml");
    INFO(msg);
    CHECK(std::regex_search(msg, std::regex(c.expect)));
  }
}

TEST_CASE("bad scene errors carry the line number", "[scene][bad-input]") {
  std::string text = test::valid_scene_text();
  text = replace_once(text, "[0.8, -0.6]", "[0.8, -9.6]");
  const std::string msg = load_error(text, "line.yaml");
  CHECK(msg.find("line.yaml:11:") != std::string::npos);
}

TEST_CASE("missing file and directory are input errors", "[scene][bad-input]") {
  CHECK_THROWS_WITH(load_scene("/nonexistent/scene.yaml"), Catch::Contains("file does not exist"));
  CHECK_THROWS_WITH(load_scene(test::scratch_dir("scene")), Catch::Contains("is a directory"));
}
