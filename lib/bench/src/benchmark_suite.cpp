#include "formbench/bench/benchmark_suite.hpp"

#include <algorithm>
#include <stdexcept>

#include "formbench/core/allocation_counter.hpp"
#include "formbench/bench/certificate_timing.hpp"
#include "formbench/bench/experiment_timing.hpp"
#include "formbench/bench/machine_info.hpp"
#include "formbench/bench/method_throughput.hpp"
#include "formbench/methods/shape_parameters.hpp"
#include "formbench/bench/planner_timing.hpp"
#include "formbench/bench/sample_summary.hpp"
#include "formbench/bench/scaling_timing.hpp"
#include "formbench/bench/step_allocations.hpp"
#include "formbench/bench/targets.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/core/random.hpp"
#include "formbench/experiment/experiment_config.hpp"
#include "formbench/methods/method_parameters.hpp"
#include "formbench/scene/scene_io.hpp"

#ifndef FORMBENCH_BENCH_SOURCE_DIR
#define FORMBENCH_BENCH_SOURCE_DIR ""
#endif

namespace formbench {
namespace fs = std::filesystem;

const std::vector<std::string>& known_bench_sections() {
  static const std::vector<std::string> kSections = {"methods", "allocations", "certificate", "planner",
                                                     "scaling", "experiment"};
  return kSections;
}

void BenchOptions::validate() const {
  if (repeats < 0) throw std::invalid_argument("bench: repeats must be >= 1 (0 = the default), got " +
                                               std::to_string(repeats));
  const auto& known = known_bench_sections();
  for (const std::string& s : sections)
    if (std::find(known.begin(), known.end(), s) == known.end())
      throw std::invalid_argument("bench: unknown section '" + s +
                                  "' (known: methods, allocations, certificate, planner, scaling, experiment)");
}

BenchPlan make_bench_plan(const BenchOptions& o) {
  o.validate();
  BenchPlan p;
  if (o.quick) {
    p.repeats = 3;
    p.trial_steps = 600;
    p.certificate_calls = 500;
    p.plan_calls = 50;
    p.exact_fit_calls = 500;
    p.ipopt_fit_calls = 10;
    p.allocation_measured_steps = 500;
    p.scaling_steps = 200;
    p.experiment_config = "configs/smoke.yaml";
  }
  if (o.repeats > 0) p.repeats = o.repeats;
  p.sections = o.sections.empty() ? known_bench_sections() : o.sections;
  return p;
}

nlohmann::json to_json(const BenchPlan& p) {
  return {{"repeats", p.repeats},
          {"trial_steps", p.trial_steps},
          {"allocation_warmup_steps", p.allocation_warmup_steps},
          {"allocation_measured_steps", p.allocation_measured_steps},
          {"certificate_robots", p.certificate_robots},
          {"certificate_calls", p.certificate_calls},
          {"plan_calls", p.plan_calls},
          {"fit_samples", p.fit_samples},
          {"exact_fit_calls", p.exact_fit_calls},
          {"ipopt_fit_calls", p.ipopt_fit_calls},
          {"scaling_agents", p.scaling_agents},
          {"scaling_steps", p.scaling_steps},
          {"experiment_config", p.experiment_config.string()},
          {"sections", p.sections}};
}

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

bool wants(const BenchPlan& p, const std::string& section) {
  return std::find(p.sections.begin(), p.sections.end(), section) != p.sections.end();
}

nlohmann::json bench_methods(const BenchPlan& p, const Scene& scene, const std::vector<MethodCase>& cases,
                             const MethodCase* fs_case, const TrialSettings& settings, std::uint64_t seed,
                             std::ostream& progress) {
  std::vector<std::vector<double>> rates(cases.size());
  std::vector<double> kernel_rates;
  for (int r = 0; r < p.repeats; ++r) {
    for (std::size_t i = 0; i < cases.size(); ++i) {
      rates[i].push_back(trial_steps_per_second(scene, cases[i], settings, p.trial_steps, seed));
      progress << "bench: methods " << r + 1 << "/" << p.repeats << " " << cases[i].label << ": "
               << format_fixed(rates[i].back(), 0) << " steps/s\n";
    }
    if (fs_case) {
      kernel_rates.push_back(closed_loop_steps_per_second(scene, *fs_case, settings, p.trial_steps, seed));
      progress << "bench: methods " << r + 1 << "/" << p.repeats << " FS step (ClosedLoopTrial::step): "
               << format_fixed(kernel_rates.back(), 0) << " steps/s\n";
    }
  }
  nlohmann::json out = {{"scene", scene.name}, {"robots", scene.num_robots()}, {"steps", p.trial_steps},
                        {"seed", seed}, {"cases", nlohmann::json::array()}};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const SampleSummary s = summarize(rates[i]);
    out["cases"].push_back({{"label", cases[i].label},
                            {"kind", cases[i].config.kind},
                            {"observed_true_cost", cases[i].observed_true_cost},
                            {"steps_per_s", to_json(s)},
                            {"us_per_step", 1e6 / s.median}});
  }
  if (fs_case) {
    const SampleSummary s = summarize(kernel_rates);
    out["fs_step_kernel"] = {{"steps_per_s", to_json(s)}, {"us_per_step", 1e6 / s.median}};
  }
  return out;
}

nlohmann::json bench_allocations(const BenchPlan& p, const Scene& scene, const std::vector<MethodCase>& cases,
                                 const TrialSettings& settings, std::uint64_t seed, std::ostream& progress) {
  nlohmann::json out = {{"available", allocation_counter_linked()},
                        {"warmup_steps", p.allocation_warmup_steps},
                        {"measured_steps", p.allocation_measured_steps},
                        {"cases", nlohmann::json::array()}};
  if (!allocation_counter_linked()) {
    out["note"] = "counting allocator not linked: build with -DFORMBENCH_BENCH_COUNT_ALLOCATIONS=ON "
                  "(scripts/bench does) or run bench_alloc_test";
    progress << "bench: allocations: not measured (" << out["note"].get<std::string>() << ")\n";
    return out;
  }
  // Deterministic counts: one measurement per method, not R.
  for (const MethodCase& c : cases) {
    const StepAllocations a =
        count_step_allocations(scene, c, settings, p.allocation_warmup_steps, p.allocation_measured_steps, seed);
    out["cases"].push_back(to_json(a));
    progress << "bench: allocations " << c.label << ": " << a.measured_calls() << " in "
             << a.measured_steps << " steps\n";
  }
  return out;
}

nlohmann::json bench_certificate(const BenchPlan& p, const Scene& scene, const BarrierCertificateConfig& config,
                                 std::uint64_t seed, std::ostream& progress) {
  nlohmann::json out = {{"calls", p.certificate_calls},
                        {"obstacles", scene.obstacles.size()},
                        {"scene_of_obstacles", scene.name},
                        {"cases", nlohmann::json::array()}};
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
    out["cases"].push_back({{"robots", robots},
                            {"rows", warm.rows},
                            {"warm_us", to_json(w)},
                            {"cold_us", to_json(c)},
                            {"warm_mean_iterations", warm.mean_iterations},
                            {"cold_mean_iterations", cold.mean_iterations},
                            {"mean_active_rows", warm.mean_active_rows},
                            {"not_optimal_calls", warm.not_optimal}});
  }
  return out;
}

nlohmann::json bench_planner(const BenchPlan& p, const Scene& scene, const MethodCase& fp_aw,
                             const TrialSettings& settings, std::uint64_t seed, std::ostream& progress) {
  const auto& params = dynamic_cast<const PlanningParameters&>(*fp_aw.config.parameters);
  std::vector<double> plan_us;
  for (int r = 0; r < p.repeats; ++r)
    plan_us.push_back(1e6 * adam_plan_seconds(scene, params, p.plan_calls, derive_seed(seed, {"plan"})));
  const SampleSummary plan = summarize(plan_us);
  progress << "bench: planner: Adam plan " << format_fixed(plan.median, 1) << " us per call\n";

  const RankOneStatistics statistics = weight_fit_statistics(
      scene, params, settings, fp_aw.observed_true_cost, p.fit_samples, derive_seed(seed, {"fit"}));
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
  const SampleSummary e = summarize(exact_us), i = summarize(ipopt_us), q = summarize(ratio);
  progress << "bench: planner: weight fit exact " << format_fixed(e.median, 2) << " us, ipopt " << format_fixed(i.median, 1)
           << " us (ratio " << format_fixed(q.median, 0) << ")\n";
  const double weight_gap = (exact.result.weights - ipopt.result.weights).cwiseAbs().maxCoeff();
  return {{"adam_iterations", params.planner.planner.adam.iterations},
          {"basis_functions", params.planner.basis.size()},
          {"plan_calls", p.plan_calls},
          {"plan_us", to_json(plan)},
          {"fit_mode", to_string(params.adaptive.fit.fit)},
          {"fit_samples", p.fit_samples},
          {"exact_fit_calls", p.exact_fit_calls},
          {"ipopt_fit_calls", p.ipopt_fit_calls},
          {"scaling_agents", p.scaling_agents},
          {"scaling_steps", p.scaling_steps},
          {"exact_fit_us", to_json(e)},
          {"ipopt_fit_us", to_json(i)},
          {"ipopt_over_exact", to_json(q)},
          {"max_weight_difference", weight_gap},
          {"exact_objective", exact.result.objective},
          {"ipopt_objective", ipopt.result.objective},
          {"exact_active_sets_examined", exact.result.iterations},
          {"ipopt_iterations", ipopt.result.iterations}};
}

nlohmann::json bench_experiment(const BenchPlan& p, const fs::path& root, std::ostream& progress) {
  const fs::path config = root / p.experiment_config;
  const Experiment experiment = load_experiment(config);
  const TemporaryFolder scratch("formbench-bench");
  std::vector<double> wall1, wall2, speedup, cores1, cores2;
  std::uint64_t peak1 = 0, peak2 = 0;
  bool phase_peak = true, identical = true, complete = true;
  int runs = 0, failed = 0;
  std::string difference;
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
    phase_peak = phase_peak && t1.peak_rss_is_phase_peak && t2.peak_rss_is_phase_peak;
    complete = complete && t1.complete && t2.complete;
    runs = t1.runs;
    failed = std::max({failed, t1.failed_runs, t2.failed_runs});
    const std::string d = first_output_difference(one, two);
    if (!d.empty() && identical) difference = d;
    identical = identical && d.empty();
    progress << "bench: experiment " << r + 1 << "/" << p.repeats << " " << p.experiment_config.string()
             << ": --jobs 1 " << format_fixed(t1.wall_s, 2) << " s, --jobs 2 " << format_fixed(t2.wall_s, 2) << " s on "
             << format_fixed(t2.cores_used(), 2) << " cores"
             << (d.empty() ? ", identical outputs" : ", outputs differ in " + d) << "\n";
    fs::remove_all(one);
    fs::remove_all(two);
  }
  nlohmann::json out = {{"config", p.experiment_config.string()},
                        {"runs", runs},
                        {"failed_runs", failed},
                        {"complete", complete},
                        {"jobs1_s", to_json(summarize(wall1))},
                        {"jobs2_s", to_json(summarize(wall2))},
                        {"speedup", to_json(summarize(speedup))},
                        {"cores_used_jobs1", to_json(summarize(cores1))},
                        {"cores_used_jobs2", to_json(summarize(cores2))},
                        {"identical_outputs", identical},
                        {"peak_rss_mb_jobs1", static_cast<double>(peak1) / (1024.0 * 1024.0)},
                        {"peak_rss_mb_jobs2", static_cast<double>(peak2) / (1024.0 * 1024.0)},
                        {"peak_rss_is_phase_peak", phase_peak}};
  if (!identical) out["first_difference"] = difference;
  return out;
}

}  // namespace

nlohmann::json run_benchmarks(const BenchOptions& options, std::ostream& progress) {
  const BenchPlan p = make_bench_plan(options);
  const fs::path root = options.root.empty() ? find_repository_root(fs::current_path()) : fs::absolute(options.root);
  const Scene scene = load_scene(root / "environments" / "env1.yaml");
  const TrialSettings settings;  // the defaults: what `formbench trial` and configs/paper.yaml use
  const std::vector<MethodCase> cases = benchmark_method_cases(root);

  nlohmann::json results;
  results["schema"] = "formbench.bench/1";
  results["machine"] = to_json(machine_info());
  results["options"] = {{"quick", options.quick}, {"seed", options.seed}, {"root", root.string()}};
  results["plan"] = to_json(p);
  const MethodCase* fs_case = nullptr;
  for (const MethodCase& c : cases)
    if (c.config.kind == "fs") fs_case = &c;
  if (wants(p, "methods"))
    results["methods"] = bench_methods(p, scene, cases, fs_case, settings, options.seed, progress);
  if (wants(p, "allocations"))
    results["allocations"] = bench_allocations(p, scene, cases, settings, options.seed, progress);
  if (wants(p, "certificate"))
    results["certificate"] = bench_certificate(
        p, scene, dynamic_cast<const ShapeParameters&>(*fs_case->config.parameters).certificate.certificate,
        options.seed, progress);
  if (wants(p, "planner")) results["planner"] = bench_planner(p, scene, cases.front(), settings, options.seed, progress);
  if (wants(p, "scaling"))
    results["scaling"] = bench_scaling(root, p.scaling_agents, p.scaling_steps, p.repeats, settings, options.seed, progress);
  if (wants(p, "experiment")) results["experiment"] = bench_experiment(p, root, progress);
  results["targets"] = evaluate_targets(results);
  return results;
}

}  // namespace formbench
