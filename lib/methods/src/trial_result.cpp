#include "formbench/methods/trial_result.hpp"

#include <stdexcept>

#include "formbench/core/join.hpp"
#include "formbench/core/printf_text.hpp"

namespace formbench {

double TrialResult::mean(const std::string& name) const {
  for (const auto& [cost, value] : means)
    if (cost == name) return value;
  throw std::out_of_range("the trial has no mean of '" + name + "'");
}

std::string TrialResult::brief() const {
  if (!ok()) return std::string("failed: ") + reason;
  std::string text = "ok:" + join(means, ",", [](const std::pair<std::string, double>& mean) {
    return printf_text(" %s %.4g", mean.first.c_str(), mean.second);
  });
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

}  // namespace formbench
