#pragma once
// The figures of `formbench bench` (benchmark_suite.hpp), one typed struct per section, written
// to JSON only by to_json (the file of --json; its layout is docs/performance.md's), through each
// record's field list (FieldWriter, formbench/core/fields.hpp) where it has one, and to text only
// by format_bench_report (benchmark_report.hpp). A section that did not run is absent.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "formbench/bench/bench_plan.hpp"
#include "formbench/bench/machine_info.hpp"
#include "formbench/bench/sample_summary.hpp"
#include "formbench/bench/scaling_timing.hpp"
#include "formbench/bench/step_allocations.hpp"

namespace formbench {

/// Whole single-threaded trials of one case (section `methods`).
struct MethodTiming {
  std::string label;
  std::string kind;                ///< the method config's kind
  std::string observed_true_cost;  ///< "" for kinds that observe none
  SampleSummary steps_per_s;
  double us_per_step = 0.0;        ///< 1e6 / median steps/s
  template <class Archive>
  void serialize(Archive& a) {
    a.field("label", label);
    a.field("kind", kind);
    a.field("observed_true_cost", observed_true_cost);
    a.field("steps_per_s", steps_per_s);
    a.field("us_per_step", us_per_step);
  }
};

/// ClosedLoopTrial::step alone of the case held to a step target.
struct StepKernelTiming {
  std::size_t case_index = 0;  ///< into MethodsSection::cases
  double target_steps_per_s = 0.0;
  SampleSummary steps_per_s;
  double us_per_step = 0.0;
};

struct MethodsSection {
  std::string scene;
  int robots = 0;
  int steps = 0;
  std::uint64_t seed = 0;
  std::vector<MethodTiming> cases;
  std::optional<StepKernelTiming> step_kernel;
};

struct AllocationCase {
  StepAllocations counts;
  bool allocates_by_design = false;  ///< not held to the no-allocation target (MethodBenchCase)
};

struct AllocationsSection {
  bool available = false;  ///< the counting allocator is linked
  int warmup_steps = 0;
  int measured_steps = 0;
  std::vector<AllocationCase> cases;
  std::string note;  ///< why nothing was measured
};

struct CertificateCase {
  int robots = 0;
  int rows = 0;
  SampleSummary warm_us, cold_us;
  double warm_mean_iterations = 0.0;
  double cold_mean_iterations = 0.0;
  double mean_active_rows = 0.0;
  long not_optimal_calls = 0;
  template <class Archive>
  void serialize(Archive& a) {
    a.field("robots", robots);
    a.field("rows", rows);
    a.field("warm_us", warm_us);
    a.field("cold_us", cold_us);
    a.field("warm_mean_iterations", warm_mean_iterations);
    a.field("cold_mean_iterations", cold_mean_iterations);
    a.field("mean_active_rows", mean_active_rows);
    a.field("not_optimal_calls", not_optimal_calls);
  }
};

struct CertificateSection {
  int calls = 0;
  std::size_t obstacles = 0;
  std::string scene_of_obstacles;
  std::vector<CertificateCase> cases;
  template <class Archive>
  void serialize(Archive& a) {
    a.field("calls", calls);
    a.field("obstacles", obstacles);
    a.field("scene_of_obstacles", scene_of_obstacles);
    a.field("cases", cases);
  }
};

struct PlannerSection {
  std::string label;  ///< the bench case it times (not in the JSON)
  int adam_iterations = 0;
  std::size_t basis_functions = 0;
  int plan_calls = 0;
  SampleSummary plan_us;
  std::string fit_mode;
  int fit_samples = 0;
  int exact_fit_calls = 0;
  int ipopt_fit_calls = 0;
  std::vector<int> scaling_agents;
  int scaling_steps = 0;
  SampleSummary exact_fit_us, ipopt_fit_us, ipopt_over_exact;
  double max_weight_difference = 0.0;
  double exact_objective = 0.0;
  double ipopt_objective = 0.0;
  int exact_active_sets_examined = 0;
  int ipopt_iterations = 0;
  /// Every member but the label.
  template <class Archive>
  void serialize(Archive& a) {
    a.field("adam_iterations", adam_iterations);
    a.field("basis_functions", basis_functions);
    a.field("plan_calls", plan_calls);
    a.field("plan_us", plan_us);
    a.field("fit_mode", fit_mode);
    a.field("fit_samples", fit_samples);
    a.field("exact_fit_calls", exact_fit_calls);
    a.field("ipopt_fit_calls", ipopt_fit_calls);
    a.field("scaling_agents", scaling_agents);
    a.field("scaling_steps", scaling_steps);
    a.field("exact_fit_us", exact_fit_us);
    a.field("ipopt_fit_us", ipopt_fit_us);
    a.field("ipopt_over_exact", ipopt_over_exact);
    a.field("max_weight_difference", max_weight_difference);
    a.field("exact_objective", exact_objective);
    a.field("ipopt_objective", ipopt_objective);
    a.field("exact_active_sets_examined", exact_active_sets_examined);
    a.field("ipopt_iterations", ipopt_iterations);
  }
};

struct ExperimentSection {
  std::string config;
  int runs = 0;
  int failed_runs = 0;
  bool complete = false;
  SampleSummary jobs1_s, jobs2_s, speedup, cores_used_jobs1, cores_used_jobs2;
  bool identical_outputs = true;
  std::string first_difference;  ///< when not identical
  double peak_rss_mb_jobs1 = 0.0;
  double peak_rss_mb_jobs2 = 0.0;
  bool peak_rss_is_phase_peak = true;
  template <class Archive>
  void serialize(Archive& a) {
    a.field("config", config);
    a.field("runs", runs);
    a.field("failed_runs", failed_runs);
    a.field("complete", complete);
    a.field("jobs1_s", jobs1_s);
    a.field("jobs2_s", jobs2_s);
    a.field("speedup", speedup);
    a.field("cores_used_jobs1", cores_used_jobs1);
    a.field("cores_used_jobs2", cores_used_jobs2);
    a.field("identical_outputs", identical_outputs);
    if (!identical_outputs) a.field("first_difference", first_difference);
    a.field("peak_rss_mb_jobs1", peak_rss_mb_jobs1);
    a.field("peak_rss_mb_jobs2", peak_rss_mb_jobs2);
    a.field("peak_rss_is_phase_peak", peak_rss_is_phase_peak);
  }
};

/// One performance target (targets.hpp).
struct BenchTarget {
  std::string id;
  std::string target;
  std::string measured = "not measured";
  std::optional<bool> met{};  ///< nullopt: not measured
  std::string note{};
};

struct BenchResults {
  MachineInfo machine;
  bool quick = false;
  std::uint64_t seed = 1;
  std::filesystem::path root;
  BenchPlan plan;
  std::optional<MethodsSection> methods;
  std::optional<AllocationsSection> allocations;
  std::optional<CertificateSection> certificate;
  std::optional<PlannerSection> planner;
  std::optional<ScalingSection> scaling;
  std::optional<ExperimentSection> experiment;
  std::vector<BenchTarget> targets;
  std::string command;  ///< the command line that made them ("formbench bench --quick")
};

/// A case's label as part of a target id or a JSON key: lower case, '-' and ' ' as '_' ("FP-AW" ->
/// "fp_aw").
std::string bench_case_id(const std::string& label);

/// The document of `formbench bench --json` (schema formbench.bench/1).
nlohmann::json to_json(const BenchResults& results);

}  // namespace formbench
