#pragma once
// Seeded generator of paper-style environments: 3.2 m x 2.0 m arena, leader with agents at the
// corners of a box around it (4 agents) or on a grid around it (any other team size), waypoints inside the arena, threats and obstacles kept a
// clearance away from the leader's closed waypoint path (and, when asked, at most a given distance
// from it). Same options, same scene.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "formbench/scene/scene.hpp"

namespace formbench {

struct SceneGeneratorOptions {
  std::uint64_t seed = 1;
  int agents = 4;
  int threats = 3;
  int obstacles = 3;
  int waypoints = 5;
  double path_clearance_m = 0.25;     ///< min distance of threats/obstacles to the leader path
  /// Max distance of the threats (obstacles) to the leader's path; infinity: anywhere beyond the
  /// clearance (the generator's first behaviour). Finite values put them along the route.
  double threat_path_max_m = std::numeric_limits<double>::infinity();
  double obstacle_path_max_m = std::numeric_limits<double>::infinity();
  /// Min distance of the obstacles alone to the leader's path (and, plus the team's reach, to its
  /// start); unset: path_clearance_m, as for the threats. Recorded in the scene's `generator` map
  /// when it differs from path_clearance_m.
  std::optional<double> obstacle_path_clearance_m;
  double obstacle_clearance_m() const { return obstacle_path_clearance_m.value_or(path_clearance_m); }
  double wall_margin_m = 0.3;         ///< waypoints and the leader start this far from the walls
  double entity_spacing_m = 0.3;      ///< min distance between threats/obstacles
  double box_half_length_m = 0.25;    ///< agent start box around the leader
  double box_half_width_m = 0.25;
  /// Spacing of the agents' start grid for any team size but 4 (formation_layout.hpp) [m].
  double grid_spacing_m = 0.2;
  std::string name = "generated";
};

/// Threats (and as many obstacles) of the scaling scenes of a team of `agents` (formbench bench,
/// docs/performance.md): the paper's 3 up to 8 agents, then one more per 8 agents, so 8 for 50
/// agents. Fewer than the agents: a 50-agent grid covers half the arena, and entities keep
/// clear of the leader's start and path.
inline int scaled_entity_count(int agents) { return 3 + (agents > 8 ? (agents - 8) / 8 : 0); }

/// Generator options of such a scene: `agents` agents, scaled_entity_count(agents) threats and
/// obstacles, named `prefix` followed by the team size.
inline SceneGeneratorOptions scaled_team_options(int agents, std::uint64_t seed, const std::string& prefix) {
  SceneGeneratorOptions o;
  o.seed = seed;
  o.agents = agents;
  o.threats = o.obstacles = scaled_entity_count(agents);
  o.name = prefix + std::to_string(agents);
  return o;
}

/// Throws std::invalid_argument saying why when the options are impossible (counts out of range,
/// a team that does not fit the arena, no room found for the threats or obstacles).
Scene generate_scene(const SceneGeneratorOptions& options);

}  // namespace formbench
