#pragma once
// FormationMethod: one formation system (FP-AW, FP, FS, AF, or an extension) behind one
// interface. Each step it receives the state and the leader's velocity and returns
// single-integrator velocities of every robot's look-ahead point (column 0 = the leader). The
// trial loop maps them to unicycle commands and steps the simulator (docs/architecture.md, "One
// step of a trial").
#include <Eigen/Dense>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "formbench/costs/cost_context.hpp"
#include "formbench/methods/step_profile.hpp"

namespace formbench {

struct MethodStepInput {
  int step = 0;
  double time_s = 0.0;
  const Eigen::Matrix3Xd* poses = nullptr;      ///< 3 x N robot poses (leader first)
  const Eigen::Matrix2Xd* lookahead = nullptr;  ///< 2 x N look-ahead points (what is controlled)
  Vec2 leader_velocity = Vec2::Zero();          ///< the waypoint controller's command
  const CostContext* context = nullptr;         ///< payload = the leader's centre
  StepProfile* profile = nullptr;               ///< time the phases here when set (step_profile.hpp)
};

/// What a method reports at the end of a trial: typed until the run record is written.
class MethodSummary {
 public:
  virtual ~MethodSummary() = default;
  /// The run record's `method_summary` object (docs/results.md).
  virtual nlohmann::json to_json() const = 0;
  /// A few words for the one-line report ("weights adopted 12 times").
  virtual std::string brief() const = 0;
};

class FormationMethod {
 public:
  virtual ~FormationMethod() = default;
  /// Fill `si` (2 x N, column 0 preset to the leader velocity) with the commanded SI velocities.
  /// Throws std::runtime_error on a failure that must fail the run (NaN, solver failure).
  virtual void step(const MethodStepInput& input, Eigen::Matrix2Xd& si) = 0;
  /// The desired agent positions of the last step (2 x M: a plan or shape slots), for traces.
  virtual const Eigen::Matrix2Xd& desired() const = 0;
  /// Names of the trace columns this method adds after the desired positions.
  virtual std::vector<std::string> trace_columns() const { return {}; }
  /// This step's values of trace_columns() (NaN where a value is absent), written into `out`.
  virtual void trace_values(std::span<double> out) const { (void)out; }
  virtual std::unique_ptr<MethodSummary> summary() const = 0;
};

}  // namespace formbench
