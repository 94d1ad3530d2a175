#include "formbench/methods/trial.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "formbench/core/atomic_file.hpp"
#include "formbench/core/random.hpp"
#include "formbench/costs/cost_context.hpp"
#include "formbench/methods/method_registry.hpp"
#include "formbench/sim/lookahead.hpp"
#include "formbench/sim/unicycle.hpp"

namespace formbench {
namespace {

/// The scene's start poses with the agents perturbed from `rng` (the run's first draws).
Eigen::Matrix3Xd perturbed_poses(const Scene& scene, const TrialSettings& settings, Rng& rng) {
  Eigen::Matrix3Xd poses = scene.initial_poses();
  const InitialPerturbation& p = settings.perturbation;
  for (int i = 1; i < scene.num_robots(); ++i) {
    poses(0, i) += rng.uniform(-p.position_m, p.position_m);
    poses(1, i) += rng.uniform(-p.position_m, p.position_m);
    poses(2, i) += rng.uniform(-p.heading_rad, p.heading_rad);
  }
  return poses;
}

/// Per-step CSV trace (columns documented in docs/results.md): the robots, the method's desired
/// positions and its own columns, then every registered true cost.
class TraceWriter {
 public:
  TraceWriter(int agents, const FormationMethod& method) : agents_(agents) {
    out_ << "step,time_s,leader_x,leader_y";
    for (int i = 0; i < agents; ++i) out_ << ",agent" << i << "_x,agent" << i << "_y";
    for (int i = 0; i < agents; ++i) out_ << ",planned" << i << "_x,planned" << i << "_y";
    for (const std::string& name : method.trace_columns()) out_ << ',' << name;
    method_values_.resize(method.trace_columns().size());
    for (const TrueCostDefinition& cost : true_cost_registry()) out_ << ',' << cost.name;
    out_ << '\n';
  }
  void row(int step, double t, const Eigen::Matrix3Xd& poses, const FormationMethod& method,
           std::span<const double> costs) {
    out_ << step;
    num(t);
    num(poses(0, 0));
    num(poses(1, 0));
    for (int i = 0; i < agents_; ++i) {
      num(poses(0, 1 + i));
      num(poses(1, 1 + i));
    }
    const Eigen::Matrix2Xd& desired = method.desired();
    const bool has = desired.cols() == agents_;
    for (int i = 0; i < agents_; ++i) {
      num(has ? desired(0, i) : NAN);
      num(has ? desired(1, i) : NAN);
    }
    method.trace_values(method_values_);
    for (double v : method_values_) num(v);
    for (double v : costs) num(v);
    out_ << '\n';
  }
  std::string text() const { return out_.str(); }

 private:
  void num(double v) {
    if (std::isnan(v)) {
      out_ << ',';
      return;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, ",%.9g", v);
    out_ << buf;
  }
  int agents_;
  std::vector<double> method_values_;
  std::ostringstream out_;
};

}  // namespace

ClosedLoopTrial::ClosedLoopTrial(const Scene& scene, const MethodConfig& method,
                                 const TrialSettings& settings, const TrialRequest& request)
    : scene_(scene),
      settings_(settings),
      rng_(request.seed),
      sim_(perturbed_poses(scene, settings, rng_), scene.arena, settings.robotarium),
      method_(make_method(method, MethodContext{scene, settings, request.observed_true_cost, rng_})),
      leader_(scene.waypoints, settings.leader),
      context_(make_cost_context(scene, sim_.poses().col(0).head<2>())) {
  const int n = scene.num_robots();
  look_.resize(2, n);
  si_.resize(2, n);
  vw_.resize(2, n);
  costs_.resize(true_cost_registry().size());
  sums_.assign(true_cost_registry().size(), 0.0);
  input_.poses = &sim_.poses();
  input_.lookahead = &look_;
  input_.context = &context_;
}

void ClosedLoopTrial::step() {
  StepProfile* profile = input_.profile;
  PhaseTimer whole(profile, &StepProfile::total_s);
  const RobotariumConstants& rc = settings_.robotarium;
  const Eigen::Matrix3Xd& poses = sim_.poses();
  {
    PhaseTimer timer(profile, &StepProfile::sim_s);
    lookahead_points(poses, rc.projection_distance_m, look_);
  }
  context_.payload = poses.col(0).head<2>();
  {
    PhaseTimer timer(profile, &StepProfile::costs_s);
    const TrueCostTerms terms = evaluate_true_costs(poses.block(0, 1, 2, scene_.num_agents()), context_,
                                                    settings_.true_costs, costs_);
    for (std::size_t i = 0; i < costs_.size(); ++i) sums_[i] += costs_[i];
    crossings_ += terms.obstacle_crossings;
  }

  input_.step = step_;
  input_.time_s = step_ * rc.dt_s;
  {
    PhaseTimer timer(profile, &StepProfile::sim_s);
    // Centre distances, as the costs are scored; only a waiting leader reads them.
    double farthest_agent_m = 0.0;
    if (settings_.leader.lag_policy == LeaderLagPolicy::kWait)
      for (int i = 1; i < scene_.num_robots(); ++i)
        farthest_agent_m = std::max(farthest_agent_m, (poses.col(i).head<2>() - poses.col(0).head<2>()).norm());
    input_.leader_velocity = leader_.velocity(look_.col(0), farthest_agent_m);
  }
  si_.setZero();
  si_.col(0) = input_.leader_velocity;
  method_->step(input_, si_);
  if (!si_.allFinite()) throw std::runtime_error("non-finite velocity command at step " + std::to_string(step_));
  {
    PhaseTimer timer(profile, &StepProfile::sim_s);
    si_to_unicycle(poses, si_, rc.projection_distance_m, rc.angular_velocity_limit_rad_s, vw_);
    sim_.step(vw_);
  }
  if (!sim_.poses().allFinite()) throw std::runtime_error("non-finite pose at step " + std::to_string(step_));
  ++step_;
  if (profile) ++profile->steps;
}

TrialResult run_trial(const Scene& scene, const MethodConfig& method, const TrialSettings& settings,
                      const TrialRequest& request) {
  try {
    ClosedLoopTrial trial(scene, method, settings, request);
    std::optional<TraceWriter> trace;
    if (!request.trace_csv.empty()) trace.emplace(scene.num_agents(), trial.method());
    for (int k = 0; k < request.steps; ++k) {
      // The trace row shows the state a step starts from and what the method made of it.
      const Eigen::Matrix3Xd before = trace ? trial.poses() : Eigen::Matrix3Xd();
      trial.step();
      if (trace) trace->row(k, k * settings.robotarium.dt_s, before, trial.method(), trial.costs());
    }
    TrialResult result;
    result.steps = request.steps;
    const double steps = std::max(1, request.steps);
    const auto& registry = true_cost_registry();
    for (std::size_t i = 0; i < registry.size(); ++i) {
      const double mean = trial.cost_sums()[i] / steps;
      if (!std::isfinite(mean)) throw std::runtime_error("mean " + registry[i].name + " is not finite");
      result.means.emplace_back(registry[i].name, mean);
    }
    result.obstacle_crossings = trial.obstacle_crossings();
    result.safety = trial.sim().safety().counts();
    result.leader_waypoint = trial.leader().current_index();
    result.leader_laps = trial.leader().laps();
    result.final_poses = trial.poses();
    result.method_summary = trial.method().summary();
    if (trace) write_file_atomically(request.trace_csv, trace->text());
    return result;
  } catch (const std::exception& e) {
    return failed_trial(request.steps, e.what());
  }
}

}  // namespace formbench
