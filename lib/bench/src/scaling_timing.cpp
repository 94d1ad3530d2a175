#include "formbench/bench/scaling_timing.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "formbench/bench/sample_summary.hpp"
#include "formbench/methods/step_profile.hpp"
#include "formbench/methods/trial.hpp"
#include "formbench/scene/scene_generator.hpp"

namespace formbench {

namespace {
/// Seed of every scaling scene: fixed, so the section times the same scenes on every machine.
constexpr std::uint64_t kScalingSceneSeed = 15;
}  // namespace

Scene scaling_scene(int agents) {
  return generate_scene(scaled_team_options(agents, kScalingSceneSeed, "scaling"));
}

std::vector<MethodCase> scaling_method_cases(const std::filesystem::path& root, int agents) {
  const std::filesystem::path dir = root / "configs" / "methods";
  std::vector<std::pair<std::string, std::string>> shape;
  if (agents != 4) shape = {{"shape.kind", "grid"}};
  auto load = [&](const std::string& label, const char* file,
                  const std::vector<std::pair<std::string, std::string>>& overrides) {
    MethodCase c;
    c.label = label;
    c.config = load_method_config((dir / file).string(), overrides);
    c.observed_true_cost = c.config.observes_true_cost ? "protection" : "";
    return c;
  };
  return {load("FP-AW", "fp-aw.yaml", {{"adaptive_weights.weights_solver", "exact"}}),
          load("FP", "fp.yaml", {}), load("FS", "fs.yaml", shape), load("AF", "af.yaml", shape)};
}

PowerLawFit fit_power_law(const std::vector<double>& n, const std::vector<double>& t) {
  if (n.size() != t.size() || n.size() < 2) throw std::invalid_argument("power-law fit: needs >= 2 points");
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const double x = std::log(n[i]), y = std::log(t[i]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double k = static_cast<double>(n.size());
  const double denominator = k * sxx - sx * sx;
  if (!(denominator > 0)) throw std::invalid_argument("power-law fit: needs two distinct team sizes");
  PowerLawFit fit;
  fit.exponent = (k * sxy - sx * sy) / denominator;
  fit.log_coefficient = (sy - fit.exponent * sx) / k;
  return fit;
}

nlohmann::json bench_scaling(const std::filesystem::path& root, const std::vector<int>& agents, int steps,
                             int repeats, const TrialSettings& settings, std::uint64_t seed,
                             std::ostream& progress) {
  nlohmann::json out = {{"steps", steps},
                        {"scene_seed", kScalingSceneSeed},
                        {"entities_rule", "threats = obstacles = 3 + max(0, N - 8) / 8 (integer division)"},
                        {"sizes", nlohmann::json::array()},
                        {"fits", nlohmann::json::array()}};
  std::vector<std::string> labels;
  std::vector<std::vector<double>> us_per_step;  // [method][size]
  for (int n : agents) {
    const Scene scene = scaling_scene(n);
    const std::vector<MethodCase> cases = scaling_method_cases(root, n);
    if (labels.empty()) {
      for (const MethodCase& c : cases) labels.push_back(c.label);
      us_per_step.resize(cases.size());
    }
    nlohmann::json size = {{"agents", n},
                           {"robots", scene.num_robots()},
                           {"threats", scene.threats.size()},
                           {"obstacles", scene.obstacles.size()},
                           {"cases", nlohmann::json::array()}};
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const MethodCase& c = cases[i];
      std::vector<double> rates;
      for (int r = 0; r < repeats; ++r) rates.push_back(closed_loop_steps_per_second(scene, c, settings, steps, seed));
      const SampleSummary s = summarize(rates);
      // One profiled run: the phase timers read the clock about a dozen times a step, so the
      // shares come from this run and the speed from the unprofiled ones.
      TrialRequest request;
      request.steps = steps;
      request.seed = seed;
      request.observed_true_cost = c.observed_true_cost;
      ClosedLoopTrial trial(scene, c.config, settings, request);
      StepProfile profile;
      trial.set_profile(&profile);
      for (int k = 0; k < steps; ++k) trial.step();
      const double total = profile.total_s > 0 ? profile.total_s : 1.0;
      const double rest = profile.total_s - profile.costs_s - profile.planner_s - profile.controller_s -
                          profile.certificate_s - profile.sim_s;
      nlohmann::json shares = {{"planner", profile.planner_s / total},
                               {"certificate", profile.certificate_s / total},
                               {"controller", profile.controller_s / total},
                               {"costs", profile.costs_s / total},
                               {"sim", profile.sim_s / total},
                               {"rest", rest / total}};
      std::string dominant;
      double largest = -1;
      for (const auto& [phase, share] : shares.items())
        if (share.get<double>() > largest) {
          largest = share.get<double>();
          dominant = phase;
        }
      us_per_step[i].push_back(1e6 / s.median);
      nlohmann::json entry = {{"label", c.label},
                              {"kind", c.config.kind},
                              {"steps_per_s", to_json(s)},
                              {"us_per_step", 1e6 / s.median},
                              {"profile_shares", shares},
                              {"dominant", dominant}};
      // The planners' Adam steps per plan over the profiled run (docs/notes/adam_stopping.md).
      const nlohmann::json summary = trial.method().summary()->to_json();
      if (summary.contains("adam_iterations")) entry["adam_iterations"] = summary["adam_iterations"];
      size["cases"].push_back(entry);
      progress << "bench: scaling N = " << n << " " << c.label << ": " << format_fixed(s.median, 0)
               << " steps/s, " << dominant << " " << format_fixed(100 * largest, 0) << "% of the step\n";
    }
    out["sizes"].push_back(size);
  }
  std::vector<double> sizes(agents.begin(), agents.end());
  for (std::size_t i = 0; i < labels.size() && sizes.size() >= 2; ++i) {
    const PowerLawFit f = fit_power_law(sizes, us_per_step[i]);
    out["fits"].push_back({{"label", labels[i]}, {"exponent", f.exponent}, {"log_coefficient", f.log_coefficient}});
  }
  return out;
}

}  // namespace formbench
