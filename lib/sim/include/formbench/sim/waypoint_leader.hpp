#pragma once
// WaypointLeader: how the leader drives through the scene's waypoints in every method (paper
// Sec. exp_and_results: "the leader will return to the first waypoint and start again").
//
//   if |xi - w_k| <= switch_radius:  k = k + 1 (after the last waypoint: k = 0, laps += 1)
//   u = si_position_control(xi, w_k, gain, speed_limit)
//
// xi is the leader's look-ahead point; u its SI velocity (mapped to (v, w) by the caller). At most
// one waypoint is passed per call, so reaching a waypoint costs one step of its own.
// What the leader does when its agents lag (the paper does not say): `drive` (the default) keeps
// to the route whatever the agents do; `wait` stands still (u = 0, no waypoint passed) at every
// step at which the farthest agent is more than lag_distance_m from the leader.
#include <vector>

#include "formbench/core/fields.hpp"
#include "formbench/scene/scene.hpp"

namespace formbench {

enum class LeaderLagPolicy { kDrive, kWait };
inline std::span<const EnumChoice<LeaderLagPolicy>> enum_choices(LeaderLagPolicy) {
  static constexpr EnumChoice<LeaderLagPolicy> kChoices[] = {{LeaderLagPolicy::kDrive, "drive"},
                                                             {LeaderLagPolicy::kWait, "wait"}};
  return kChoices;
}

struct WaypointLeaderConfig {
  double gain = 1.0;               ///< SI position-controller gain (1/s)
  double speed_limit_m_s = 0.1;    ///< magnitude limit of the SI velocity
  double switch_radius_m = 0.05;   ///< a waypoint counts as reached within this distance
  LeaderLagPolicy lag_policy = LeaderLagPolicy::kDrive;
  double lag_distance_m = 1.0;     ///< `wait`: farthest agent-leader distance the leader waits at
  /// Throws FieldError naming the bad key.
  void validate() const { check_fields(*this); }
  template <class Archive>
  void serialize(Archive& a) {
    a.field("gain", gain, kPositive);
    a.field("speed_limit_m_s", speed_limit_m_s, kPositive);
    a.field("switch_radius_m", switch_radius_m, kPositive);
    a.field("lag_policy", lag_policy);
    a.field("lag_distance_m", lag_distance_m, kPositive);
  }
};

class WaypointLeader {
 public:
  /// Throws std::invalid_argument for an empty waypoint list, a non-finite waypoint or an
  /// invalid config.
  explicit WaypointLeader(std::vector<Vec2> waypoints, WaypointLeaderConfig cfg = {});

  /// Advance to the next waypoint if the current one is reached, then return the SI velocity.
  /// `farthest_agent_m`: the largest agent-leader distance now, read only by lag_policy `wait`
  /// (which returns 0 and passes no waypoint while it exceeds lag_distance_m).
  Vec2 velocity(const Vec2& lookahead_point, double farthest_agent_m = 0.0);
  /// Steps at which the leader waited for its agents (lag_policy `wait`).
  long waited_steps() const { return waited_; }

  int current_index() const { return index_; }
  /// How many times the last waypoint has been passed (the route restarted).
  int laps() const { return laps_; }
  const Vec2& current_waypoint() const { return waypoints_[static_cast<std::size_t>(index_)]; }
  const std::vector<Vec2>& waypoints() const { return waypoints_; }
  const WaypointLeaderConfig& config() const { return cfg_; }

 private:
  std::vector<Vec2> waypoints_;
  WaypointLeaderConfig cfg_;
  int index_ = 0;
  int laps_ = 0;
  long waited_ = 0;
};

}  // namespace formbench
