#pragma once
// TrialSettings: what every method of an experiment shares in a trial: the simulator constants,
// the leader's waypoint controller, the true-cost parameters (the metric must be the same for
// every method) and the seeded perturbation of the agents' initial poses.
#include "formbench/core/yaml_reader.hpp"
#include "formbench/costs/true_costs.hpp"
#include "formbench/sim/robotarium_constants.hpp"
#include "formbench/sim/waypoint_leader.hpp"

namespace formbench {

struct TrialSettings {
  RobotariumConstants robotarium;
  WaypointLeaderConfig leader;
  TrueCostConfig true_costs;
  double perturbation_position_m = 0.02;   ///< uniform in [-p, p] per coordinate of each agent
  double perturbation_heading_rad = 0.1;   ///< uniform in [-h, h] on each agent's heading
};

/// Reads the optional sections `leader`, `true_cost_parameters` and `initial_perturbation` of an
/// experiment file (defaults above when absent). Throws InputError.
TrialSettings parse_trial_settings(YamlReader& experiment);

}  // namespace formbench
