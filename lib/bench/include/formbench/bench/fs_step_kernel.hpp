#pragma once
// The FS step as the performance target counts it, assembled from the library parts in the
// order of run_trial but without its per-trial bookkeeping (virtual method call, finiteness
// checks, run record):
//   look-ahead points -> true costs of the state (protection, obstacle, violation)
//   -> leader waypoint velocity -> box slots -> Lyapunov formation controller
//   -> barrier certificate (pairs, walls, obstacles) -> SI-to-unicycle map
//   -> Robotarium safety checks -> wheel clip and unicycle step
// With the same scene, config and initial poses it drives the robots exactly as an FS trial
// whose seed gives no perturbation; the benchmark compares it with the whole FS trial.
#include <Eigen/Dense>
#include <optional>

#include "formbench/control/box_shape.hpp"
#include "formbench/control/lyapunov_formation_controller.hpp"
#include "formbench/costs/cost_context.hpp"
#include "formbench/costs/true_costs.hpp"
#include "formbench/methods/method_parameters.hpp"
#include "formbench/methods/trial_settings.hpp"
#include "formbench/scene/scene.hpp"
#include "formbench/sim/barrier_certificate.hpp"
#include "formbench/sim/safety_monitor.hpp"
#include "formbench/sim/waypoint_leader.hpp"

namespace formbench {

class FsStepKernel {
 public:
  /// `fs`: the parameters of an fs method (box, controller, certificate). The scene must
  /// outlive the kernel. Throws std::invalid_argument when the scene has not 4 agents.
  FsStepKernel(const Scene& scene, const MethodParameters& fs, const TrialSettings& settings);

  /// One simulation step. Allocation-free when the parts it calls are.
  void step();

  const Eigen::Matrix3Xd& poses() const { return poses_; }
  long steps() const { return steps_; }
  /// Sum over steps of protection + obstacle + violation: the work's result, so that nothing
  /// can be optimised away, and a check that the kernel computed real costs.
  double cost_sum() const { return cost_sum_; }
  const BarrierCertificate& certificate() const { return *certificate_; }

 private:
  const Scene& scene_;
  TrialSettings settings_;
  std::vector<Vec2> obstacles_;
  WaypointLeader leader_;
  SafetyMonitor monitor_;
  BoxShape box_;
  LyapunovFormationController controller_;
  std::optional<BarrierCertificate> certificate_;
  CostContext context_;
  Eigen::Matrix3Xd poses_;
  Eigen::Matrix2Xd look_, look_agents_, slots_, u_, si_, certified_, vw_;
  long steps_ = 0;
  double cost_sum_ = 0.0;
};

/// Steps per second of `steps` kernel steps (the construction is not timed).
double fs_kernel_steps_per_second(const Scene& scene, const MethodParameters& fs,
                                  const TrialSettings& settings, int steps);

}  // namespace formbench
