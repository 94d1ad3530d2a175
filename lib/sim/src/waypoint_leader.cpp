#include "formbench/sim/waypoint_leader.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "formbench/sim/si_position_controller.hpp"

namespace formbench {

WaypointLeader::WaypointLeader(std::vector<Vec2> waypoints, WaypointLeaderConfig cfg)
    : waypoints_(std::move(waypoints)), cfg_(cfg) {
  cfg_.validate();
  if (waypoints_.empty()) throw std::invalid_argument("WaypointLeader: no waypoints");
  for (std::size_t k = 0; k < waypoints_.size(); ++k)
    if (!waypoints_[k].allFinite())
      throw std::invalid_argument("WaypointLeader: waypoint " + std::to_string(k) + " is not finite");
}

Vec2 WaypointLeader::velocity(const Vec2& lookahead_point, double farthest_agent_m) {
  if (cfg_.lag_policy == LeaderLagPolicy::kWait && farthest_agent_m > cfg_.lag_distance_m) {
    ++waited_;
    return Vec2::Zero();
  }
  if ((lookahead_point - current_waypoint()).norm() <= cfg_.switch_radius_m) {
    ++index_;
    if (index_ == static_cast<int>(waypoints_.size())) {
      index_ = 0;
      ++laps_;
    }
  }
  return si_position_control(lookahead_point, current_waypoint(), cfg_.gain, cfg_.speed_limit_m_s);
}

}  // namespace formbench
