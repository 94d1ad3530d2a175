#pragma once
// Seeded generator of paper-style environments: 3.2 m x 2.0 m arena, leader with agents at the
// corners of a box around it, waypoints inside the arena, threats and obstacles kept a
// clearance away from the leader's closed waypoint path. Same options, same scene.
#include <cstdint>

#include "formbench/scene/scene.hpp"

namespace formbench {

struct SceneGeneratorOptions {
  std::uint64_t seed = 1;
  int agents = 4;
  int threats = 3;
  int obstacles = 3;
  int waypoints = 5;
  double path_clearance_m = 0.25;     ///< min distance of threats/obstacles to the leader path
  double wall_margin_m = 0.3;         ///< waypoints and the leader start this far from the walls
  double entity_spacing_m = 0.3;      ///< min distance between threats/obstacles
  double box_half_length_m = 0.25;    ///< agent start box around the leader
  double box_half_width_m = 0.25;
  std::string name = "generated";
};

/// Throws std::invalid_argument when the options are impossible (counts < 0, no placement found).
Scene generate_scene(const SceneGeneratorOptions& options);

}  // namespace formbench
