#pragma once
// CostContext: what a cost needs besides the agents' positions: the payload (the leader, robot 0)
// and the static threats and obstacles of the scene. It only points at the entity lists, so
// building one per simulation step copies nothing.
#include <span>
#include <vector>

#include "formbench/scene/scene.hpp"

namespace formbench {

struct CostContext {
  Vec2 payload = Vec2::Zero();                       ///< protected robot's position [m]
  const std::vector<Vec2>* threats = nullptr;        ///< threat positions [m]; null = none
  const std::vector<Vec2>* obstacles = nullptr;      ///< obstacle positions [m]; null = none

  std::span<const Vec2> threat_positions() const {
    return threats ? std::span<const Vec2>(*threats) : std::span<const Vec2>();
  }
  std::span<const Vec2> obstacle_positions() const {
    return obstacles ? std::span<const Vec2>(*obstacles) : std::span<const Vec2>();
  }
};

/// A context on `scene`'s threats and obstacles with the payload at `payload`. The scene must
/// outlive the context.
CostContext make_cost_context(const Scene& scene, const Vec2& payload);

}  // namespace formbench
