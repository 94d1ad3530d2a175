#pragma once
// TrialSettings: what every method of an experiment shares in a trial: the simulator constants,
// the leader's waypoint controller, the true-cost parameters (the metric must be the same for
// every method) and the seeded perturbation of the agents' initial poses.
#include "formbench/core/fields.hpp"
#include "formbench/costs/true_costs.hpp"
#include "formbench/sim/robotarium_constants.hpp"
#include "formbench/sim/waypoint_leader.hpp"

namespace formbench {

/// YAML section `initial_perturbation`: trials differ by this seeded jitter of the agents' start.
struct InitialPerturbation {
  double position_m = 0.02;   ///< uniform in [-p, p] per coordinate of each agent, p <= 0.05
  double heading_rad = 0.1;   ///< uniform in [-h, h] on each agent's heading, h <= 3.2
  /// Throws FieldError naming the bad key.
  void validate() const { check_fields(*this); }
  template <class Archive>
  void serialize(Archive& a) {
    a.field("position_m", position_m, ValueRange::between(0, 0.05));
    a.field("heading_rad", heading_rad, ValueRange::between(0, 3.2));
  }
};

struct TrialSettings {
  RobotariumConstants robotarium;  ///< fixed: the Robotarium's, not configurable
  WaypointLeaderConfig leader;
  TrueCostConfig true_costs;
  InitialPerturbation perturbation;
  /// The experiment file's sections (each optional: the defaults above when absent).
  template <class Archive>
  void serialize(Archive& a) {
    a.field("leader", leader);
    a.field("true_cost_parameters", true_costs);
    a.field("initial_perturbation", perturbation);
  }
};

}  // namespace formbench
