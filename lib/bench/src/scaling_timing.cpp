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
  std::vector<MethodCase> cases;
  for (const MethodKind& kind : method_registry())
    for (const MethodScalingCase& listed : kind.bench.scaling) {
      ConfigOverrides overrides = listed.overrides;
      if (agents != 4) overrides.insert(overrides.end(), listed.large_team_overrides.begin(), listed.large_team_overrides.end());
      MethodCase c;
      c.label = listed.label;
      c.config = load_method_config((dir / listed.config).string(), overrides);
      c.observed_true_cost = c.config.observes_true_cost ? "protection" : "";
      c.kind = &kind;
      c.large_team_target_steps_per_s = listed.large_team_target_steps_per_s;
      cases.push_back(std::move(c));
    }
  return cases;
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

std::vector<std::pair<std::string, double>> PhaseShares::named() const {
  return {{"certificate", certificate}, {"controller", controller}, {"costs", costs},
          {"planner", planner},         {"rest", rest},             {"sim", sim}};
}

std::pair<std::string, double> PhaseShares::largest() const {
  std::pair<std::string, double> best{"", -1.0};
  for (const auto& [phase, share] : named())
    if (share > best.second) best = {phase, share};
  return best;
}

ScalingSection bench_scaling(const std::filesystem::path& root, const std::vector<int>& agents, int steps,
                             int repeats, const TrialSettings& settings, std::uint64_t seed,
                             std::ostream& progress) {
  ScalingSection out;
  out.steps = steps;
  out.scene_seed = kScalingSceneSeed;
  out.entities_rule = "threats = obstacles = 3 + max(0, N - 8) / 8 (integer division)";
  std::vector<std::string> labels;
  std::vector<std::vector<double>> us_per_step;  // [method][size]
  for (int n : agents) {
    const Scene scene = scaling_scene(n);
    const std::vector<MethodCase> cases = scaling_method_cases(root, n);
    if (labels.empty()) {
      for (const MethodCase& c : cases) labels.push_back(c.label);
      us_per_step.resize(cases.size());
    }
    ScalingSize size;
    size.agents = n;
    size.robots = scene.num_robots();
    size.threats = scene.threats.size();
    size.obstacles = scene.obstacles.size();
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const MethodCase& c = cases[i];
      std::vector<double> rates;
      for (int r = 0; r < repeats; ++r) rates.push_back(closed_loop_steps_per_second(scene, c, settings, steps, seed));
      ScalingCase entry;
      entry.label = c.label;
      entry.kind = c.config.kind;
      entry.steps_per_s = summarize(rates);
      entry.us_per_step = 1e6 / entry.steps_per_s.median;
      entry.large_team_target_steps_per_s = c.large_team_target_steps_per_s;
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
      entry.shares = {profile.planner_s / total, profile.certificate_s / total, profile.controller_s / total,
                      profile.costs_s / total,   profile.sim_s / total,         rest / total};
      // The planners' Adam steps per plan over the profiled run (docs/notes/adam_stopping.md), as
      // the method's summary reports them: its record form is the only one a kind exposes.
      const nlohmann::json summary = trial.method().summary()->to_json();
      if (summary.contains("adam_iterations")) {
        const nlohmann::json& it = summary["adam_iterations"];
        entry.adam_iterations = AdamIterations{it.at("mean").get<double>(), it.at("p95").get<int>(), it.at("max").get<int>()};
      }
      us_per_step[i].push_back(entry.us_per_step);
      const auto [dominant, largest] = entry.shares.largest();
      progress << "bench: scaling N = " << n << " " << c.label << ": " << format_fixed(entry.steps_per_s.median, 0)
               << " steps/s, " << dominant << " " << format_fixed(100 * largest, 0) << "% of the step\n";
      size.cases.push_back(std::move(entry));
    }
    out.sizes.push_back(std::move(size));
  }
  std::vector<double> sizes(agents.begin(), agents.end());
  for (std::size_t i = 0; i < labels.size() && sizes.size() >= 2; ++i)
    out.fits.push_back({labels[i], fit_power_law(sizes, us_per_step[i])});
  return out;
}

}  // namespace formbench
