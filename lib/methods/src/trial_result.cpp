#include "formbench/methods/trial_result.hpp"

#include <cstdio>
#include <stdexcept>

namespace formbench {

const char* to_string(RunStatus status) { return status == RunStatus::kOk ? "ok" : "failed"; }

std::optional<RunStatus> run_status_from_string(std::string_view text) {
  if (text == "ok") return RunStatus::kOk;
  if (text == "failed") return RunStatus::kFailed;
  return std::nullopt;
}

double TrialResult::mean(const std::string& name) const {
  for (const auto& [cost, value] : means)
    if (cost == name) return value;
  throw std::out_of_range("the trial has no mean of '" + name + "'");
}

std::string TrialResult::brief() const {
  if (!ok()) return std::string("failed: ") + reason;
  std::string text = "ok:";
  char buf[64];
  for (std::size_t i = 0; i < means.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s %s %.4g", i ? "," : "", means[i].first.c_str(), means[i].second);
    text += buf;
  }
  text += "; collisions " + std::to_string(safety.collision) + ", boundary " + std::to_string(safety.boundary);
  if (method_summary) text += "; " + method_summary->brief();
  return text;
}

TrialResult failed_trial(int steps, std::string reason) {
  TrialResult r;
  r.status = RunStatus::kFailed;
  r.reason = std::move(reason);
  r.steps = steps;
  return r;
}

nlohmann::json to_json(const TrialResult& r) {
  nlohmann::json j;
  j["status"] = to_string(r.status);
  j["reason"] = r.reason;
  j["steps"] = r.steps;
  if (!r.ok()) return j;
  nlohmann::json means = nlohmann::json::object();
  for (const auto& [name, value] : r.means) means[name] = value;
  j["means"] = std::move(means);
  j["obstacle_crossings"] = r.obstacle_crossings;
  j["safety"] = {{"boundary", r.safety.boundary}, {"collision", r.safety.collision}, {"actuator", r.safety.actuator}};
  j["leader"] = {{"waypoint", r.leader_waypoint}, {"laps", r.leader_laps}};
  j["final_poses"] = nlohmann::json::array();
  for (Eigen::Index i = 0; i < r.final_poses.cols(); ++i)
    j["final_poses"].push_back({r.final_poses(0, i), r.final_poses(1, i), r.final_poses(2, i)});
  j["method_summary"] = r.method_summary ? r.method_summary->to_json() : nlohmann::json::object();
  return j;
}

}  // namespace formbench
