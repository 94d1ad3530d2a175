#include "formbench/bench/fs_step_kernel.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "formbench/sim/lookahead.hpp"
#include "formbench/sim/unicycle.hpp"

namespace formbench {

FsStepKernel::FsStepKernel(const Scene& scene, const MethodParameters& fs, const TrialSettings& settings)
    : scene_(scene),
      settings_(settings),
      leader_(scene.waypoints, settings.leader),
      monitor_(scene.num_robots(), scene.arena, settings.robotarium),
      box_(fs.box, 0.0),
      controller_(scene.num_agents(), fs.controller),
      context_(make_cost_context(scene, scene.leader.head<2>())),
      poses_(scene.initial_poses()) {
  const int n = scene.num_robots();
  const int m = scene.num_agents();
  if (m != kBoxCorners)
    throw std::invalid_argument("FsStepKernel: the box shape needs 4 agents, the scene has " + std::to_string(m));
  if (fs.certificate_enabled) certificate_.emplace(fs.certificate, scene.arena);
  if (fs.certificate_obstacle_rows) obstacles_ = scene.obstacles;
  look_.resize(2, n);
  look_agents_.resize(2, m);
  slots_.resize(2, m);
  u_.resize(2, m);
  si_.resize(2, n);
  certified_.resize(2, n);
  vw_.resize(2, n);
}

void FsStepKernel::step() {
  const RobotariumConstants& rc = settings_.robotarium;
  const int m = scene_.num_agents();
  lookahead_points(poses_, rc.projection_distance_m, look_);
  context_.payload = poses_.col(0).head<2>();
  const TrueCostValues costs = evaluate_true_costs(poses_.block(0, 1, 2, m), context_, settings_.true_costs);
  cost_sum_ += costs.protection + costs.obstacle + costs.violation;

  const Vec2 leader_velocity = leader_.velocity(look_.col(0));
  const Vec2 leader = look_.col(0);
  look_agents_ = look_.block(0, 1, 2, m);
  box_.update_heading(leader_velocity, rc.dt_s);
  slots_ = box_.slots(leader);
  controller_.compute(look_agents_, slots_, leader, leader, leader_velocity, u_);
  si_.col(0) = leader_velocity;
  si_.block(0, 1, 2, m) = u_;
  const Eigen::Matrix2Xd* command = &si_;
  if (certificate_) {
    certificate_->apply(look_, si_, obstacles_, certified_);
    command = &certified_;
  }
  si_to_unicycle(poses_, *command, rc.projection_distance_m, rc.angular_velocity_limit_rad_s, vw_);
  monitor_.check(poses_, vw_);
  step_unicycles(poses_, vw_, rc);
  ++steps_;
}

double fs_kernel_steps_per_second(const Scene& scene, const MethodParameters& fs,
                                  const TrialSettings& settings, int steps) {
  FsStepKernel kernel(scene, fs, settings);
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) kernel.step();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!kernel.poses().allFinite() || !std::isfinite(kernel.cost_sum()))
    throw std::runtime_error("FS step kernel: non-finite state after " + std::to_string(steps) + " steps");
  return wall_s > 0.0 ? steps / wall_s : 0.0;
}

}  // namespace formbench
