#pragma once
// FormationMethod: one formation system (FP-AW, FP, FS, AF) behind one interface.
// Each step it receives the state and the leader's velocity and returns single-integrator
// velocities of every robot's look-ahead point (column 0 = the leader). The trial loop maps them
// to unicycle commands and steps the simulator (architecture.md §1).
#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "formbench/costs/cost_context.hpp"

namespace formbench {

struct MethodStepInput {
  int step = 0;
  double time_s = 0.0;
  const Eigen::Matrix3Xd* poses = nullptr;      ///< 3 x N robot poses (leader first)
  const Eigen::Matrix2Xd* lookahead = nullptr;  ///< 2 x N look-ahead points (what is controlled)
  Vec2 leader_velocity = Vec2::Zero();          ///< the waypoint controller's command
  const CostContext* context = nullptr;         ///< payload = the leader's centre
};

/// Per-step values a method exposes to traces (absent ones stay NaN).
struct MethodTraceValues {
  Eigen::Matrix2Xd desired;        ///< 2 x M desired agent positions (plan or shape slots)
  Eigen::VectorXd weights;         ///< surrogate weights (empty for FS, AF)
  Eigen::VectorXd basis;           ///< basis values f(plan), so sum_k w_k f_k = surrogate
  double surrogate = NAN;          ///< weighted surrogate value at the plan
  double sigma_min = NAN;          ///< Theorem 1 diagnostic: smallest singular value of A
  double observed_true_cost = NAN; ///< the true cost FP-AW observed this step
};

class FormationMethod {
 public:
  virtual ~FormationMethod() = default;
  /// Fill `si` (2 x N, column 0 preset to the leader velocity) with the commanded SI velocities.
  /// Throws std::runtime_error on a failure that must fail the run (NaN, solver failure).
  virtual void step(const MethodStepInput& input, Eigen::Matrix2Xd& si) = 0;
  virtual const MethodTraceValues& trace_values() const = 0;
  /// Method-specific summary for the run record (weights, fit counts, certificate statistics).
  virtual nlohmann::json summary() const = 0;
};

}  // namespace formbench
