#include "formbench/bench/method_throughput.hpp"

#include <chrono>
#include <stdexcept>

#include "formbench/methods/trial.hpp"

namespace formbench {

std::vector<MethodCase> benchmark_method_cases(const std::filesystem::path& root,
                                               const std::string& observed_true_cost) {
  const std::filesystem::path dir = root / "configs" / "methods";
  std::vector<MethodCase> cases;
  for (const MethodKind& kind : method_registry())
    for (const MethodBenchCase& listed : kind.bench.cases) {
      MethodCase c;
      c.label = listed.label;
      c.config = load_method_config((dir / listed.config).string(), listed.overrides);
      if (c.config.kind != kind.kind)
        throw std::runtime_error("bench case '" + listed.label + "' of kind " + kind.kind + ": " + listed.config +
                                 " is of kind " + c.config.kind);
      c.observed_true_cost = c.config.observes_true_cost ? observed_true_cost : "";
      c.kind = &kind;
      c.allocates_by_design = listed.allocates_by_design;
      c.times_planner = listed.times_planner;
      c.times_certificate = listed.times_certificate;
      c.step_target_steps_per_s = listed.step_target_steps_per_s;
      cases.push_back(std::move(c));
    }
  return cases;
}

TrialResult run_benchmark_trial(const Scene& scene, const MethodCase& method, const TrialSettings& settings,
                                int steps, std::uint64_t seed, const std::string& purpose) {
  TrialRequest request;
  request.steps = steps;
  request.seed = seed;
  request.observed_true_cost = method.observed_true_cost;
  TrialResult result = run_trial(scene, method.config, settings, request);
  if (!result.ok()) throw std::runtime_error(purpose + " trial of " + method.label + " failed: " + result.reason);
  return result;
}

double trial_steps_per_second(const Scene& scene, const MethodCase& method,
                              const TrialSettings& settings, int steps, std::uint64_t seed) {
  const auto start = std::chrono::steady_clock::now();
  const TrialResult result = run_benchmark_trial(scene, method, settings, steps, seed, "benchmark");
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return wall_s > 0.0 ? steps / wall_s : 0.0;
}

}  // namespace formbench

namespace formbench {

double closed_loop_steps_per_second(const Scene& scene, const MethodCase& method,
                                    const TrialSettings& settings, int steps, std::uint64_t seed) {
  TrialRequest request;
  request.steps = steps;
  request.seed = seed;
  request.observed_true_cost = method.observed_true_cost;
  ClosedLoopTrial trial(scene, method.config, settings, request);
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) trial.step();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return wall_s > 0.0 ? steps / wall_s : 0.0;
}

}  // namespace formbench
