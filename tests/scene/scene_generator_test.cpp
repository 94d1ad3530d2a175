#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "formbench/scene/scene_generator.hpp"
#include "formbench/scene/scene_io.hpp"
#include "source_dir.hpp"

using namespace formbench;

namespace {
double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}
/// Distance of `p` to the leader's closed path (start -> w0 -> ... -> w_{n-1} -> w0).
double path_distance(const Scene& s, const Vec2& p) {
  double d = distance_to_segment(p, s.leader.head<2>(), s.waypoints[0]);
  for (std::size_t i = 0; i < s.waypoints.size(); ++i)
    d = std::min(d, distance_to_segment(p, s.waypoints[i], s.waypoints[(i + 1) % s.waypoints.size()]));
  return d;
}
/// Generator options of `seed` whose threats stand between 0.05 and 0.3 m of the route.
SceneGeneratorOptions threats_near_route(std::uint64_t seed) {
  SceneGeneratorOptions o;
  o.seed = seed;
  o.path_clearance_m = 0.05;
  o.threat_path_max_m = 0.3;
  return o;
}
}  // namespace

TEST_CASE("the generator is deterministic and valid", "[scene][generator]") {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    SceneGeneratorOptions o;
    o.seed = seed;
    const Scene a = generate_scene(o);
    const Scene b = generate_scene(o);
    CHECK(scene_to_yaml(a) == scene_to_yaml(b));
    REQUIRE_NOTHROW(validate_scene(a));
    CHECK(a.num_agents() == 4);
    CHECK(a.waypoints.size() == 5);
    CHECK(a.threats.size() == 3);
    CHECK(a.obstacles.size() == 3);
    CHECK(a.generator["seed"] == seed);
    // Threats and obstacles keep the clearance from the leader's closed path.
    std::vector<std::pair<Vec2, Vec2>> segs{{a.leader.head<2>(), a.waypoints[0]}};
    for (std::size_t i = 0; i < a.waypoints.size(); ++i)
      segs.push_back({a.waypoints[i], a.waypoints[(i + 1) % a.waypoints.size()]});
    for (const auto* list : {&a.threats, &a.obstacles})
      for (const Vec2& p : *list)
        for (const auto& [u, v] : segs) CHECK(distance_to_segment(p, u, v) >= o.path_clearance_m - 1e-12);
  }
  SceneGeneratorOptions o1, o2;
  o1.seed = 1;
  o2.seed = 2;
  CHECK(scene_to_yaml(generate_scene(o1)) != scene_to_yaml(generate_scene(o2)));
}

TEST_CASE("impossible generator options are rejected", "[scene][generator]") {
  SceneGeneratorOptions o;
  o.threats = -1;
  CHECK_THROWS_AS(generate_scene(o), std::invalid_argument);
  o.threats = 200;
  o.path_clearance_m = 0.6;
  CHECK_THROWS_AS(generate_scene(o), std::invalid_argument);
}

TEST_CASE("the generator keeps threats and obstacles within their largest distance of the route",
          "[scene][generator]") {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SceneGeneratorOptions o = threats_near_route(seed);
    o.threats = 6;
    o.obstacle_path_max_m = 0.5;
    const Scene s = generate_scene(o);
    REQUIRE(s.threats.size() == 6);
    for (const Vec2& p : s.threats) {
      CHECK(path_distance(s, p) >= 0.05 - 1e-12);
      CHECK(path_distance(s, p) <= 0.3 + 1e-12);
    }
    for (const Vec2& p : s.obstacles) CHECK(path_distance(s, p) <= 0.5 + 1e-12);
    CHECK(s.generator["threat_path_max_m"] == 0.3);
    CHECK(s.generator["obstacle_path_max_m"] == 0.5);
    CHECK(scene_to_yaml(s) == scene_to_yaml(generate_scene(o)));
  }
  // The obstacles' own clearance: they keep it, the threats keep --clearance.
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    SceneGeneratorOptions o = threats_near_route(seed);
    o.obstacle_path_clearance_m = 0.6;
    const Scene s = generate_scene(o);
    for (const Vec2& p : s.obstacles) CHECK(path_distance(s, p) >= 0.6 - 1e-12);
    for (const Vec2& p : s.threats) CHECK(path_distance(s, p) <= 0.3 + 1e-12);
    CHECK(s.generator["obstacle_path_clearance_m"] == 0.6);
  }
  SceneGeneratorOptions narrow;
  narrow.obstacle_path_clearance_m = 0.6;
  narrow.obstacle_path_max_m = 0.5;  // below the obstacles' own clearance
  CHECK_THROWS_WITH(generate_scene(narrow), Catch::Contains("obstacles") && Catch::Contains("clearance 0.6"));
  narrow = SceneGeneratorOptions{};
  narrow.obstacle_path_clearance_m = -0.1;
  CHECK_THROWS_WITH(generate_scene(narrow), Catch::Contains("obstacles' clearance"));
  // Unset, the band is not recorded (and the scenes are the first generator's: next test case).
  SceneGeneratorOptions plain;
  CHECK_FALSE(generate_scene(plain).generator.contains("threat_path_max_m"));
  CHECK_FALSE(generate_scene(plain).generator.contains("obstacle_path_clearance_m"));
  plain.obstacle_path_clearance_m = plain.path_clearance_m;  // the same as --clearance: the same file
  CHECK(scene_to_yaml(generate_scene(plain)) == scene_to_yaml(generate_scene(SceneGeneratorOptions{})));
  // A band of width <= 0 (or NaN) is refused, naming what is wrong.
  SceneGeneratorOptions empty_band;
  empty_band.threat_path_max_m = empty_band.path_clearance_m;
  CHECK_THROWS_WITH(generate_scene(empty_band), Catch::Contains("threats") && Catch::Contains("exceed their clearance"));
  empty_band = SceneGeneratorOptions{};
  empty_band.obstacle_path_max_m = std::nan("");
  CHECK_THROWS_WITH(generate_scene(empty_band), Catch::Contains("obstacles"));
  // A band too narrow for the count fails with the band in the message.
  SceneGeneratorOptions crowded;
  crowded.threats = 40;
  crowded.threat_path_max_m = 0.3;
  CHECK_THROWS_WITH(generate_scene(crowded), Catch::Contains("at most 0.3 m"));
}

TEST_CASE("the generator's defaults still write the committed environments byte for byte",
          "[scene][generator]") {
  // environments/env1..4.yaml are seeds 101..104 and the evaluation set seeds 1001..1020
  // (docs/scenes.md); the options added since must not move a draw or a written byte.
  auto regenerated = [](std::uint64_t seed, const std::string& name, const std::string& description) {
    SceneGeneratorOptions o;
    o.seed = seed;
    o.name = name;
    Scene s = generate_scene(o);
    if (!description.empty()) s.description = description + " (" + s.description + ")";
    return scene_to_yaml(s);
  };
  for (int k = 1; k <= 4; ++k) {
    const std::filesystem::path file = kSource / "environments" / ("env" + std::to_string(k) + ".yaml");
    const Scene committed = load_scene(file);
    const std::string prefix = "Environment " + std::to_string(k) + " (reported)";
    CHECK(regenerated(100 + k, committed.name, prefix) == scene_to_yaml(committed));
  }
  for (int k = 1; k <= 20; ++k) {
    char name[16];
    std::snprintf(name, sizeof name, "eval%02d", k);
    const Scene committed = load_scene(kSource / "environments" / "evaluation" / (std::string(name) + ".yaml"));
    Scene fresh = generate_scene([&] {
      SceneGeneratorOptions o;
      o.seed = 1000 + k;
      o.name = name;
      return o;
    }());
    fresh.description = committed.description;  // the description is free text
    CHECK(scene_to_yaml(fresh) == scene_to_yaml(committed));
  }
}
