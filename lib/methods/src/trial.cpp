#include "formbench/methods/trial.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "formbench/core/atomic_file.hpp"
#include "formbench/core/random.hpp"
#include "formbench/costs/cost_context.hpp"
#include "formbench/methods/method_factory.hpp"
#include "formbench/sim/lookahead.hpp"
#include "formbench/sim/safety_monitor.hpp"
#include "formbench/sim/unicycle.hpp"
#include "formbench/sim/waypoint_leader.hpp"

namespace formbench {
namespace {

/// Per-step CSV trace (columns documented in docs/results.md).
class TraceWriter {
 public:
  TraceWriter(int agents, int weights) : agents_(agents), weights_(weights) {
    out_ << "step,time_s,leader_x,leader_y";
    for (int i = 0; i < agents; ++i) out_ << ",agent" << i << "_x,agent" << i << "_y";
    for (int i = 0; i < agents; ++i) out_ << ",planned" << i << "_x,planned" << i << "_y";
    for (int k = 0; k < weights; ++k) out_ << ",w" << k;
    for (int k = 0; k < weights; ++k) out_ << ",f" << k;
    out_ << ",surrogate,observed_true_cost,protection,protection_raw,obstacle,violation,sigma_min\n";
  }
  void row(int step, double t, const Eigen::Matrix3Xd& poses, const MethodTraceValues& m,
           const TrueCostValues& c) {
    out_ << step;
    num(t);
    num(poses(0, 0));
    num(poses(1, 0));
    for (int i = 0; i < agents_; ++i) {
      num(poses(0, 1 + i));
      num(poses(1, 1 + i));
    }
    for (int i = 0; i < agents_; ++i) {
      const bool has = m.desired.cols() == agents_;
      num(has ? m.desired(0, i) : NAN);
      num(has ? m.desired(1, i) : NAN);
    }
    for (int k = 0; k < weights_; ++k) num(k < m.weights.size() ? m.weights[k] : NAN);
    for (int k = 0; k < weights_; ++k) num(k < m.basis.size() ? m.basis[k] : NAN);
    num(m.surrogate);
    num(m.observed_true_cost);
    num(c.protection);
    num(c.protection_raw);
    num(c.obstacle);
    num(c.violation);
    num(m.sigma_min);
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
  int agents_, weights_;
  std::ostringstream out_;
};

}  // namespace

nlohmann::json run_trial(const Scene& scene, const MethodConfig& method,
                         const TrialSettings& settings, const TrialRequest& request) {
  nlohmann::json record;
  record["status"] = "ok";
  record["reason"] = "";
  record["steps"] = request.steps;
  try {
    Rng rng(request.seed);
    const int n = scene.num_robots();
    const int m = scene.num_agents();
    Eigen::Matrix3Xd poses = scene.initial_poses();
    // Trials differ by a seeded perturbation of the agents' start poses (and each method's draws).
    for (int i = 1; i < n; ++i) {
      poses(0, i) += rng.uniform(-settings.perturbation_position_m, settings.perturbation_position_m);
      poses(1, i) += rng.uniform(-settings.perturbation_position_m, settings.perturbation_position_m);
      poses(2, i) += rng.uniform(-settings.perturbation_heading_rad, settings.perturbation_heading_rad);
    }
    std::unique_ptr<FormationMethod> formation =
        make_method(method, scene, settings, request.observed_true_cost, rng);
    WaypointLeader leader(scene.waypoints, settings.leader);
    SafetyMonitor monitor(n, scene.arena, settings.robotarium);
    const RobotariumConstants& rc = settings.robotarium;

    Eigen::Matrix2Xd look(2, n), si(2, n), vw(2, n);
    double sum_protection = 0, sum_protection_raw = 0, sum_obstacle = 0, sum_violation = 0;
    long crossings = 0;
    std::optional<TraceWriter> trace;
    CostContext context = make_cost_context(scene, poses.col(0).head<2>());
    MethodStepInput input;
    input.poses = &poses;
    input.lookahead = &look;
    input.context = &context;
    for (int k = 0; k < request.steps; ++k) {
      lookahead_points(poses, rc.projection_distance_m, look);
      context.payload = poses.col(0).head<2>();
      const TrueCostValues costs =
          evaluate_true_costs(poses.block(0, 1, 2, m), context, settings.true_costs);
      sum_protection += costs.protection;
      sum_protection_raw += costs.protection_raw;
      sum_obstacle += costs.obstacle;
      sum_violation += costs.violation;
      crossings += costs.obstacle_crossings;

      input.step = k;
      input.time_s = k * rc.dt_s;
      input.leader_velocity = leader.velocity(look.col(0));
      si.setZero();
      si.col(0) = input.leader_velocity;
      formation->step(input, si);
      if (!si.allFinite())
        throw std::runtime_error("non-finite velocity command at step " + std::to_string(k));
      if (!request.trace_csv.empty()) {
        if (!trace) trace.emplace(m, static_cast<int>(formation->trace_values().weights.size()));
        trace->row(k, input.time_s, poses, formation->trace_values(), costs);
      }
      si_to_unicycle(poses, si, rc.projection_distance_m, rc.angular_velocity_limit_rad_s, vw);
      monitor.check(poses, vw);
      step_unicycles(poses, vw, rc);
      if (!poses.allFinite()) throw std::runtime_error("non-finite pose at step " + std::to_string(k));
    }
    const double steps = std::max(1, request.steps);
    record["means"] = {{"protection", sum_protection / steps},
                       {"protection_raw", sum_protection_raw / steps},
                       {"obstacle", sum_obstacle / steps},
                       {"violation", sum_violation / steps}};
    for (const auto& [name, value] : record["means"].items())
      if (!std::isfinite(value.get<double>())) throw std::runtime_error("mean " + name + " is not finite");
    record["obstacle_crossings"] = crossings;
    const SafetyCounts sc = monitor.counts();
    record["safety"] = {{"boundary", sc.boundary}, {"collision", sc.collision}, {"actuator", sc.actuator}};
    record["leader"] = {{"waypoint", leader.current_index()}, {"laps", leader.laps()}};
    record["final_poses"] = nlohmann::json::array();
    for (int i = 0; i < n; ++i)
      record["final_poses"].push_back({poses(0, i), poses(1, i), poses(2, i)});
    record["method_summary"] = formation->summary();
    if (trace) write_file_atomically(request.trace_csv, trace->text());
  } catch (const std::exception& e) {
    record["status"] = "failed";
    record["reason"] = e.what();
    record.erase("means");
  }
  return record;
}

}  // namespace formbench
