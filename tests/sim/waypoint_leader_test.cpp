// The leader's waypoint controller: switching at the radius, looping after the last waypoint.
#include <catch2/catch.hpp>

#include <limits>

#include "formbench/sim/waypoint_leader.hpp"
#include "field_round_trip.hpp"

namespace formbench {

TEST_CASE("waypoint leader switches within the radius and loops", "[sim][leader]") {
  const std::vector<Vec2> route{{0.5, 0.0}, {0.5, 0.5}, {-0.5, 0.5}};
  WaypointLeader leader(route);
  REQUIRE(leader.current_index() == 0);
  Vec2 p(0.0, 0.0);
  std::vector<int> visited{0};
  const double dt = 0.033;
  for (int step = 0; step < 4000; ++step) {
    const Vec2 u = leader.velocity(p);
    CHECK(u.norm() <= leader.config().speed_limit_m_s + 1e-12);
    // Always heads straight for the current waypoint.
    const Vec2 to_goal = leader.current_waypoint() - p;
    CHECK(u.dot(to_goal) >= 0.0);
    CHECK(std::abs(u.x() * to_goal.y() - u.y() * to_goal.x()) < 1e-12);
    if (leader.current_index() != visited.back()) visited.push_back(leader.current_index());
    p += dt * u;
  }
  // 4000 steps at <= 0.1 m/s cover <= 13.2 m; one lap is 0.5 + 0.5 + 1.0 + |(-0.5,0.5)-(0.5,0)|.
  REQUIRE(visited.size() >= 7);
  const std::vector<int> expected_start{0, 1, 2, 0, 1, 2, 0};
  CHECK(std::vector<int>(visited.begin(), visited.begin() + 7) == expected_start);
  CHECK(leader.laps() >= 2);
}

TEST_CASE("waypoint leader switch radius and config checks", "[sim][leader]") {
  WaypointLeader leader({{1.0, 0.0}, {2.0, 0.0}});
  leader.velocity({1.0 - 0.051, 0.0});
  CHECK(leader.current_index() == 0);
  const Vec2 u = leader.velocity({1.0 - 0.049, 0.0});
  CHECK(leader.current_index() == 1);
  CHECK(u.x() == Approx(0.1));  // now heading for (2, 0), capped at 0.1 m/s
  leader.velocity({2.0, 0.0});
  CHECK(leader.current_index() == 0);
  CHECK(leader.laps() == 1);
  // A gain below the saturation: u = gain (w - p).
  WaypointLeaderConfig slow;
  slow.gain = 0.5;
  WaypointLeader near({{0.1, 0.0}}, slow);
  CHECK(near.velocity({0.0, 0.0}).x() == Approx(0.05));
  CHECK_THROWS_AS(WaypointLeader({}), std::invalid_argument);
  WaypointLeaderConfig bad;
  bad.switch_radius_m = 0.0;
  CHECK_THROWS_AS(bad.validate(), std::invalid_argument);
  CHECK_THROWS_AS(WaypointLeader({{0.0, 0.0}}, bad), std::invalid_argument);
}

TEST_CASE("waypoint leader lag policy: drive ignores the agents, wait stands still while one lags",
          "[sim][leader]") {
  const std::vector<Vec2> route{{1.0, 0.0}, {1.0, 1.0}};
  WaypointLeader driver(route);
  CHECK(driver.config().lag_policy == LeaderLagPolicy::kDrive);
  CHECK(driver.velocity({0.0, 0.0}, 5.0).x() == Approx(0.1));  // a lagging agent changes nothing
  CHECK(driver.waited_steps() == 0);

  WaypointLeaderConfig waiting;
  waiting.lag_policy = LeaderLagPolicy::kWait;
  waiting.lag_distance_m = 0.5;
  WaypointLeader leader(route, waiting);
  CHECK(leader.velocity({0.0, 0.0}, 0.5).x() == Approx(0.1));  // at the distance: drives
  CHECK(leader.velocity({0.0, 0.0}, 0.51) == Vec2::Zero());    // beyond it: waits
  CHECK(leader.waited_steps() == 1);
  // Waiting passes no waypoint, even on top of one; once the agents are back it switches.
  CHECK(leader.velocity({1.0, 0.0}, 0.6) == Vec2::Zero());
  CHECK(leader.current_index() == 0);
  const Vec2 u = leader.velocity({1.0, 0.0}, 0.2);
  CHECK(leader.current_index() == 1);
  CHECK(u.y() == Approx(0.1));
  CHECK(leader.waited_steps() == 2);

  WaypointLeaderConfig bad = waiting;
  bad.lag_distance_m = 0.0;
  CHECK_THROWS_WITH(bad.validate(), Catch::Contains("lag_distance_m"));
  bad.lag_distance_m = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(bad.validate(), Catch::Contains("lag_distance_m"));
}

TEST_CASE("waypoint leader lag keys are read when given and written with their defaults", "[sim][leader]") {
  WaypointLeaderConfig config;
  const nlohmann::json absent = read_and_write_fields("speed_limit_m_s: 0.2", "leader.yaml", config);
  CHECK(absent["lag_policy"] == "drive");
  CHECK(absent["lag_distance_m"] == 1.0);
  read_and_write_fields("{lag_policy: wait, lag_distance_m: 0.8}", "leader.yaml", config);
  CHECK(config.lag_policy == LeaderLagPolicy::kWait);
  CHECK(config.lag_distance_m == 0.8);
  CHECK_THROWS_WITH(read_and_write_fields("lag_policy: stop", "leader.yaml", config),
                    Catch::Contains("lag_policy") && Catch::Contains("drive, wait"));
  CHECK_THROWS_WITH(read_and_write_fields("lag_distance_m: -1", "leader.yaml", config),
                    Catch::Contains("lag_distance_m"));
}

}  // namespace formbench
