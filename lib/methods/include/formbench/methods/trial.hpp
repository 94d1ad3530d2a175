#pragma once
// The closed-loop trial of a method in a scene (docs/architecture.md, "One step of a trial"):
//   look-ahead points -> true costs of the state (value only, every registered cost)
//   -> leader waypoint velocity -> method (planner/controller[/certificate])
//   -> SI-to-unicycle map -> Robotarium safety checks, wheel clip and unicycle step.
// ClosedLoopTrial is that step (the benchmark times it); run_trial runs a whole trial.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "formbench/core/random.hpp"
#include "formbench/methods/formation_method.hpp"
#include "formbench/methods/method_config.hpp"
#include "formbench/methods/trial_result.hpp"
#include "formbench/methods/trial_settings.hpp"
#include "formbench/scene/scene.hpp"
#include "formbench/sim/unicycle_sim.hpp"
#include "formbench/sim/waypoint_leader.hpp"

namespace formbench {

struct TrialRequest {
  int steps = 3000;
  std::uint64_t seed = 0;
  std::string observed_true_cost;  ///< for methods that observe one (FP-AW); "" otherwise
  std::string trace_csv;           ///< write a per-step CSV here when not empty
};

class ClosedLoopTrial {
 public:
  /// Perturbs the agents' start poses from the seed and builds the method. Throws on a method
  /// that cannot be built for the scene.
  ClosedLoopTrial(const Scene& scene, const MethodConfig& method, const TrialSettings& settings,
                  const TrialRequest& request);
  /// One step. Throws std::runtime_error on a non-finite command or pose (or a method failure).
  /// Does not allocate once the method's own buffers are warm.
  void step();

  /// Time the phases of every following step into `profile` (nullptr: stop timing).
  void set_profile(StepProfile* profile) { input_.profile = profile; }

  int steps_done() const { return step_; }
  const Eigen::Matrix3Xd& poses() const { return sim_.poses(); }
  /// This step's true costs of the state before it moved (registry order).
  std::span<const double> costs() const { return costs_; }
  /// Sums over the steps done of costs() (registry order).
  std::span<const double> cost_sums() const { return sums_; }
  long obstacle_crossings() const { return crossings_; }
  const FormationMethod& method() const { return *method_; }
  const UnicycleSim& sim() const { return sim_; }
  const WaypointLeader& leader() const { return leader_; }

 private:
  const Scene& scene_;
  const TrialSettings& settings_;
  Rng rng_;
  UnicycleSim sim_;
  std::unique_ptr<FormationMethod> method_;
  WaypointLeader leader_;
  CostContext context_;
  MethodStepInput input_;
  Eigen::Matrix2Xd look_, si_, vw_;
  std::vector<double> costs_, sums_;
  long crossings_ = 0;
  int step_ = 0;
};

/// A whole trial. A failure inside it (exception, NaN) returns status failed with the reason.
TrialResult run_trial(const Scene& scene, const MethodConfig& method, const TrialSettings& settings,
                      const TrialRequest& request);

}  // namespace formbench
