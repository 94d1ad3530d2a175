#include "formbench/bench/benchmark_suite.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "formbench/core/allocation_counter.hpp"
#include "formbench/bench/certificate_timing.hpp"
#include "formbench/bench/experiment_timing.hpp"
#include "formbench/bench/machine_info.hpp"
#include "formbench/bench/method_throughput.hpp"
#include "formbench/bench/planner_timing.hpp"
#include "formbench/bench/sample_summary.hpp"
#include "formbench/bench/scaling_timing.hpp"
#include "formbench/bench/step_allocations.hpp"
#include "formbench/bench/targets.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/core/random.hpp"
#include "formbench/experiment/experiment_config.hpp"
#include "formbench/methods/certificate_settings.hpp"
#include "formbench/methods/method_registry.hpp"
#include "formbench/methods/planning_parameters.hpp"
#include "formbench/scene/scene_io.hpp"

#ifndef FORMBENCH_BENCH_SOURCE_DIR
#define FORMBENCH_BENCH_SOURCE_DIR ""
#endif

namespace formbench {
namespace fs = std::filesystem;

fs::path find_repository_root(const fs::path& start) {
  auto holds_repository = [](const fs::path& d) {
    return fs::is_regular_file(d / "environments" / "env1.yaml") && fs::is_regular_file(d / "configs" / "paper.yaml");
  };
  for (fs::path d = fs::absolute(start); !d.empty(); d = d.parent_path()) {
    if (holds_repository(d)) return d;
    if (d == d.parent_path()) break;
  }
  const fs::path built_from = FORMBENCH_BENCH_SOURCE_DIR;
  if (!built_from.empty() && holds_repository(built_from)) return built_from;
  throw InputError({start.string()}, "--root",
                   "no environments/env1.yaml and configs/paper.yaml here or above; give the repository with --root");
}

namespace {

MethodsSection bench_methods(const BenchPlan& p, const Scene& scene, const std::vector<MethodCase>& cases,
                             const TrialSettings& settings, std::uint64_t seed, std::ostream& progress) {
  std::optional<std::size_t> kernel;  // the case whose step alone is held to a target
  for (std::size_t i = 0; i < cases.size(); ++i)
    if (!kernel && cases[i].step_target_steps_per_s > 0) kernel = i;
  std::vector<std::vector<double>> rates(cases.size());
  std::vector<double> kernel_rates;
  for (int r = 0; r < p.repeats; ++r) {
    for (std::size_t i = 0; i < cases.size(); ++i) {
      rates[i].push_back(trial_steps_per_second(scene, cases[i], settings, p.trial_steps, seed));
      progress << "bench: methods " << r + 1 << "/" << p.repeats << " " << cases[i].label << ": "
               << format_fixed(rates[i].back(), 0) << " steps/s\n";
    }
    if (kernel) {
      kernel_rates.push_back(closed_loop_steps_per_second(scene, cases[*kernel], settings, p.trial_steps, seed));
      progress << "bench: methods " << r + 1 << "/" << p.repeats << " " << cases[*kernel].label
               << " step (ClosedLoopTrial::step): " << format_fixed(kernel_rates.back(), 0) << " steps/s\n";
    }
  }
  MethodsSection out{scene.name, scene.num_robots(), p.trial_steps, seed, {}, std::nullopt};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const SampleSummary s = summarize(rates[i]);
    out.cases.push_back({cases[i].label, cases[i].config.kind, cases[i].observed_true_cost, s, 1e6 / s.median});
  }
  if (kernel) {
    const SampleSummary s = summarize(kernel_rates);
    out.step_kernel = StepKernelTiming{*kernel, cases[*kernel].step_target_steps_per_s, s, 1e6 / s.median};
  }
  return out;
}

AllocationsSection bench_allocations(const BenchPlan& p, const Scene& scene, const std::vector<MethodCase>& cases,
                                     const TrialSettings& settings, std::uint64_t seed, std::ostream& progress) {
  AllocationsSection out;
  out.available = allocation_counter_linked();
  out.warmup_steps = p.allocation_warmup_steps;
  out.measured_steps = p.allocation_measured_steps;
  if (!out.available) {
    out.note = "counting allocator not linked: build with -DFORMBENCH_BENCH_COUNT_ALLOCATIONS=ON "
               "(scripts/bench does) or run bench_alloc_test";
    progress << "bench: allocations: not measured (" << out.note << ")\n";
    return out;
  }
  // Deterministic counts: one measurement per method, not R.
  for (const MethodCase& c : cases) {
    const StepAllocations a =
        count_step_allocations(scene, c, settings, p.allocation_warmup_steps, p.allocation_measured_steps, seed);
    out.cases.push_back({a, c.allocates_by_design});
    progress << "bench: allocations " << c.label << ": " << a.measured_calls() << " in "
             << a.measured_steps << " steps\n";
  }
  return out;
}

CertificateSection bench_certificate(const BenchPlan& p, const Scene& scene, const BarrierCertificateConfig& config,
                                     std::uint64_t seed, std::ostream& progress) {
  CertificateSection out{p.certificate_calls, scene.obstacles.size(), scene.name, {}};
  for (int robots : p.certificate_robots) {
    const CertificateSequence sequence = record_certificate_sequence(
        robots, p.certificate_calls, derive_seed(seed, {"certificate", std::to_string(robots)}), scene.arena,
        scene.obstacles, config);
    std::vector<double> warm_us, cold_us;
    CertificateReplay warm, cold;
    for (int r = 0; r < p.repeats; ++r) {
      warm = replay_certificate(sequence, true);
      cold = replay_certificate(sequence, false);
      warm_us.push_back(1e6 * warm.seconds_per_call);
      cold_us.push_back(1e6 * cold.seconds_per_call);
    }
    const SampleSummary w = summarize(warm_us), c = summarize(cold_us);
    progress << "bench: certificate N = " << robots << ": warm " << format_fixed(w.median, 1) << " us, cold "
             << format_fixed(c.median, 1) << " us per call\n";
    out.cases.push_back({robots, warm.rows, w, c, warm.mean_iterations, cold.mean_iterations, warm.mean_active_rows,
                         warm.not_optimal});
  }
  return out;
}

PlannerSection bench_planner(const BenchPlan& p, const Scene& scene, const MethodCase& planning,
                             const PlanningParameters& params, const TrialSettings& settings, std::uint64_t seed,
                             std::ostream& progress) {
  std::vector<double> plan_us;
  for (int r = 0; r < p.repeats; ++r)
    plan_us.push_back(1e6 * adam_plan_seconds(scene, params, p.plan_calls, derive_seed(seed, {"plan"})));
  PlannerSection out;
  out.label = planning.label;
  out.plan_us = summarize(plan_us);
  progress << "bench: planner: Adam plan " << format_fixed(out.plan_us.median, 1) << " us per call\n";

  const RankOneStatistics statistics = weight_fit_statistics(
      scene, params, settings, planning.observed_true_cost, p.fit_samples, derive_seed(seed, {"fit"}));
  WeightFitConfig exact_config = params.adaptive.fit, ipopt_config = params.adaptive.fit;
  exact_config.solver = WeightsSolverKind::kExact;
  ipopt_config.solver = WeightsSolverKind::kIpopt;
  std::vector<double> exact_us, ipopt_us, ratio;
  WeightFitTiming exact, ipopt;
  for (int r = 0; r < p.repeats; ++r) {
    exact = time_weight_fit(statistics, exact_config, p.exact_fit_calls);
    ipopt = time_weight_fit(statistics, ipopt_config, p.ipopt_fit_calls);
    exact_us.push_back(1e6 * exact.seconds_per_fit);
    ipopt_us.push_back(1e6 * ipopt.seconds_per_fit);
    ratio.push_back(ipopt.seconds_per_fit / exact.seconds_per_fit);
  }
  out.exact_fit_us = summarize(exact_us);
  out.ipopt_fit_us = summarize(ipopt_us);
  out.ipopt_over_exact = summarize(ratio);
  progress << "bench: planner: weight fit exact " << format_fixed(out.exact_fit_us.median, 2) << " us, ipopt "
           << format_fixed(out.ipopt_fit_us.median, 1) << " us (ratio " << format_fixed(out.ipopt_over_exact.median, 0)
           << ")\n";
  out.adam_iterations = params.planner.planner.adam.iterations;
  out.basis_functions = params.planner.basis.size();
  out.plan_calls = p.plan_calls;
  out.fit_mode = to_string(params.adaptive.fit.fit);
  out.fit_samples = p.fit_samples;
  out.exact_fit_calls = p.exact_fit_calls;
  out.ipopt_fit_calls = p.ipopt_fit_calls;
  out.scaling_agents = p.scaling_agents;
  out.scaling_steps = p.scaling_steps;
  out.max_weight_difference = (exact.result.weights - ipopt.result.weights).cwiseAbs().maxCoeff();
  out.exact_objective = exact.result.objective;
  out.ipopt_objective = ipopt.result.objective;
  out.exact_active_sets_examined = exact.result.iterations;
  out.ipopt_iterations = ipopt.result.iterations;
  return out;
}

ExperimentSection bench_experiment(const BenchPlan& p, const fs::path& root, std::ostream& progress) {
  const fs::path config = root / p.experiment_config;
  const Experiment experiment = load_experiment(config);
  const TemporaryFolder scratch("formbench-bench");
  std::vector<double> wall1, wall2, speedup, cores1, cores2;
  std::uint64_t peak1 = 0, peak2 = 0;
  bool complete = true;
  ExperimentSection out;
  out.config = p.experiment_config.string();
  for (int r = 0; r < p.repeats; ++r) {
    const fs::path one = scratch.path() / ("r" + std::to_string(r) + "-jobs1");
    const fs::path two = scratch.path() / ("r" + std::to_string(r) + "-jobs2");
    const ExperimentTiming t1 = time_experiment(experiment, 1, one);
    const ExperimentTiming t2 = time_experiment(experiment, 2, two);
    wall1.push_back(t1.wall_s);
    wall2.push_back(t2.wall_s);
    speedup.push_back(t1.wall_s / t2.wall_s);
    cores1.push_back(t1.cores_used());
    cores2.push_back(t2.cores_used());
    peak1 = std::max(peak1, t1.peak_rss_bytes);
    peak2 = std::max(peak2, t2.peak_rss_bytes);
    out.peak_rss_is_phase_peak = out.peak_rss_is_phase_peak && t1.peak_rss_is_phase_peak && t2.peak_rss_is_phase_peak;
    complete = complete && t1.complete && t2.complete;
    out.runs = t1.runs;
    out.failed_runs = std::max({out.failed_runs, t1.failed_runs, t2.failed_runs});
    const std::string d = first_output_difference(one, two);
    if (!d.empty() && out.identical_outputs) out.first_difference = d;
    out.identical_outputs = out.identical_outputs && d.empty();
    progress << "bench: experiment " << r + 1 << "/" << p.repeats << " " << p.experiment_config.string()
             << ": --jobs 1 " << format_fixed(t1.wall_s, 2) << " s, --jobs 2 " << format_fixed(t2.wall_s, 2) << " s on "
             << format_fixed(t2.cores_used(), 2) << " cores"
             << (d.empty() ? ", identical outputs" : ", outputs differ in " + d) << "\n";
    fs::remove_all(one);
    fs::remove_all(two);
  }
  out.complete = complete;
  out.jobs1_s = summarize(wall1);
  out.jobs2_s = summarize(wall2);
  out.speedup = summarize(speedup);
  out.cores_used_jobs1 = summarize(cores1);
  out.cores_used_jobs2 = summarize(cores2);
  out.peak_rss_mb_jobs1 = static_cast<double>(peak1) / (1024.0 * 1024.0);
  out.peak_rss_mb_jobs2 = static_cast<double>(peak2) / (1024.0 * 1024.0);
  return out;
}

/// The case of `cases` flagged by `role`, or nullptr.
const MethodCase* case_that(const std::vector<MethodCase>& cases, bool MethodCase::*role) {
  for (const MethodCase& c : cases)
    if (c.*role) return &c;
  return nullptr;
}

}  // namespace

BenchResults run_benchmarks(const BenchOptions& options, std::ostream& progress) {
  BenchResults results;
  results.plan = make_bench_plan(options);
  const BenchPlan& p = results.plan;
  const fs::path root = options.root.empty() ? find_repository_root(fs::current_path()) : fs::absolute(options.root);
  const Scene scene = load_scene(root / "environments" / "env1.yaml");
  const TrialSettings settings;  // the defaults: what `formbench trial` and configs/paper.yaml use
  const std::vector<MethodCase> cases = benchmark_method_cases(root);

  results.machine = machine_info();
  results.quick = options.quick;
  results.seed = options.seed;
  results.root = root;
  if (p.wants("methods")) results.methods = bench_methods(p, scene, cases, settings, options.seed, progress);
  if (p.wants("allocations"))
    results.allocations = bench_allocations(p, scene, cases, settings, options.seed, progress);
  if (p.wants("certificate")) {
    const MethodCase* c = case_that(cases, &MethodCase::times_certificate);
    const CertificateSettings* certificate = c && c->kind->bench.certificate ? c->kind->bench.certificate(*c->config.parameters) : nullptr;
    if (!certificate) throw std::runtime_error("bench: no registered method kind times the certificate");
    results.certificate = bench_certificate(p, scene, certificate->certificate, options.seed, progress);
  }
  if (p.wants("planner")) {
    const MethodCase* c = case_that(cases, &MethodCase::times_planner);
    const PlanningParameters* planning = c && c->kind->bench.planning ? c->kind->bench.planning(*c->config.parameters) : nullptr;
    if (!planning) throw std::runtime_error("bench: no registered method kind times the planner");
    results.planner = bench_planner(p, scene, *c, *planning, settings, options.seed, progress);
  }
  if (p.wants("scaling"))
    results.scaling = bench_scaling(root, p.scaling_agents, p.scaling_steps, p.repeats, settings, options.seed, progress);
  if (p.wants("experiment")) results.experiment = bench_experiment(p, root, progress);
  results.targets = evaluate_targets(results);
  return results;
}

}  // namespace formbench
