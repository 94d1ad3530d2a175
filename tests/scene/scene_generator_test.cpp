#include <catch2/catch.hpp>

#include "formbench/scene/scene_generator.hpp"
#include "formbench/scene/scene_io.hpp"

using namespace formbench;

namespace {
double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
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
