#pragma once
// What `formbench bench` is asked to do (BenchOptions, from the command line) and the sizes a run
// uses (BenchPlan, derived from the options and recorded with the figures).
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace formbench {

/// Section names in the order they run.
const std::vector<std::string>& known_bench_sections();

struct BenchOptions {
  bool quick = false;                 ///< smaller sizes and the smoke experiment
  int repeats = 0;                    ///< R; 0 means 5, or 3 with quick
  std::filesystem::path root;         ///< repository root; empty: find_repository_root()
  std::vector<std::string> sections;  ///< empty: every section
  std::uint64_t seed = 1;             ///< seeds every trial and random input of the benchmark
  /// Throws std::invalid_argument naming the bad field (repeats < 0, unknown section).
  void validate() const;
};

/// The sizes a run uses, derived from the options (recorded in the JSON).
struct BenchPlan {
  int repeats = 5;
  int trial_steps = 3000;          ///< steps of each timed trial and of the step kernel
  int allocation_warmup_steps = 100;    ///< as tests/bench/step_allocations_test.cpp
  int allocation_measured_steps = 1500;
  std::vector<int> certificate_robots{5, 10, 20, 50};
  int certificate_calls = 2000;
  int plan_calls = 200;
  int fit_samples = 200;
  int exact_fit_calls = 2000;
  int ipopt_fit_calls = 50;
  std::vector<int> scaling_agents{4, 8, 16, 32, 50};
  int scaling_steps = 600;
  std::filesystem::path experiment_config = "configs/paper.yaml";  ///< relative to the root
  std::vector<std::string> sections;
  bool wants(const std::string& section) const;
  /// The JSON fields (written by FieldWriter, formbench/core/fields.hpp).
  template <class Archive>
  void serialize(Archive& a) {
    a.field("repeats", repeats);
    a.field("trial_steps", trial_steps);
    a.field("allocation_warmup_steps", allocation_warmup_steps);
    a.field("allocation_measured_steps", allocation_measured_steps);
    a.field("certificate_robots", certificate_robots);
    a.field("certificate_calls", certificate_calls);
    a.field("plan_calls", plan_calls);
    a.field("fit_samples", fit_samples);
    a.field("exact_fit_calls", exact_fit_calls);
    a.field("ipopt_fit_calls", ipopt_fit_calls);
    a.field("scaling_agents", scaling_agents);
    a.field("scaling_steps", scaling_steps);
    a.field("experiment_config", experiment_config);
    a.field("sections", sections);
  }
};
BenchPlan make_bench_plan(const BenchOptions& options);
nlohmann::json to_json(const BenchPlan& plan);

}  // namespace formbench
