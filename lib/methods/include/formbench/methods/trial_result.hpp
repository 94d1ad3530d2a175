#pragma once
// TrialResult: what one closed-loop trial produced, typed until the run record is made from it
// (RunRecord, formbench/experiment/run_record.hpp; schema in docs/results.md).
#include <Eigen/Dense>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "formbench/core/fields.hpp"
#include "formbench/methods/formation_method.hpp"
#include "formbench/sim/safety_monitor.hpp"

namespace formbench {

enum class RunStatus { kOk, kFailed };
inline std::span<const EnumChoice<RunStatus>> enum_choices(RunStatus) {
  static constexpr EnumChoice<RunStatus> kChoices[] = {{RunStatus::kOk, "ok"}, {RunStatus::kFailed, "failed"}};
  return kChoices;
}

struct TrialResult {
  RunStatus status = RunStatus::kOk;
  std::string reason;  ///< why it failed ("" when ok)
  int steps = 0;
  /// Mean over steps of every registered true cost, registry order (empty when failed).
  std::vector<std::pair<std::string, double>> means;
  long obstacle_crossings = 0;  ///< agent-obstacle pairs below the distance floor, summed over steps
  SafetyCounts safety;          ///< the Robotarium's counters
  int leader_waypoint = 0, leader_laps = 0;
  Eigen::Matrix3Xd final_poses;
  std::shared_ptr<const MethodSummary> method_summary;

  bool ok() const { return status == RunStatus::kOk; }
  /// The mean of `name`; throws std::out_of_range when it has none.
  double mean(const std::string& name) const;
  /// One line: "ok: protection 0.062, obstacle 9.93, ...; collisions 0, boundary 0; <method>".
  std::string brief() const;
};

/// A failed result with `reason`.
TrialResult failed_trial(int steps, std::string reason);

}  // namespace formbench
