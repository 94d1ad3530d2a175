// Targets are judged from the benchmark figures: met on the right side of each threshold, not met
// on the other, and "not measured" when the section did not run. The cases a target is about
// (the step of FS, the large team of FP-AW and FS) come from the method registry's bench entries.
#include <catch2/catch.hpp>
#include <map>

#include "formbench/bench/targets.hpp"
#include "formbench/methods/method_registry.hpp"

using namespace formbench;

namespace {

SampleSummary summary(double median) { return summarize({median}); }

/// The registered large-team and step thresholds of the case `label`.
double step_target(const std::string& label) {
  for (const MethodKind& k : method_registry())
    for (const MethodBenchCase& c : k.bench.cases)
      if (c.label == label) return c.step_target_steps_per_s;
  return 0;
}
double large_team_target(const std::string& label) {
  for (const MethodKind& k : method_registry())
    for (const MethodScalingCase& c : k.bench.scaling)
      if (c.label == label) return c.large_team_target_steps_per_s;
  return 0;
}

BenchResults results(double step_factor, double n50_us, double ratio, double speedup, bool identical,
                     long allocations, double peak_mb, double large_team_factor = 1.1) {
  BenchResults r;
  r.machine.load_average_1min = 0.5;
  ScalingSize n50;
  n50.agents = 50;
  for (const char* label : {"FP-AW", "FS"}) {
    ScalingCase c;
    c.label = label;
    c.steps_per_s = summary(large_team_target(label) * large_team_factor);
    n50.cases.push_back(c);
  }
  r.scaling = ScalingSection{};
  r.scaling->sizes = {n50};
  r.methods = MethodsSection{};
  r.methods->cases = {{"FS", "fs", "", summary(0.9 * step_target("FS") * step_factor), 1.0}};
  r.methods->step_kernel = StepKernelTiming{0, step_target("FS"), summary(step_target("FS") * step_factor), 1.0};
  r.certificate = CertificateSection{};
  r.certificate->cases = {{20, 0, summary(1.0), summary(2.0), 0, 0, 0, 0},
                          {50, 0, summary(n50_us), summary(2 * n50_us), 0, 0, 0, 0}};
  r.planner = PlannerSection{};
  r.planner->ipopt_over_exact = summary(ratio);
  r.planner->max_weight_difference = 1e-7;
  r.experiment = ExperimentSection{};
  r.experiment->config = "configs/paper.yaml";
  r.experiment->speedup = summary(speedup);
  r.experiment->cores_used_jobs2 = summary(speedup);
  r.experiment->identical_outputs = identical;
  r.experiment->peak_rss_mb_jobs1 = peak_mb / 2;
  r.experiment->peak_rss_mb_jobs2 = peak_mb;
  r.allocations = AllocationsSection{};
  r.allocations->available = true;
  r.allocations->measured_steps = 200;
  auto counted = [](const std::string& label, std::uint64_t calls, bool by_design) {
    AllocationCase c;
    c.counts.label = label;
    c.counts.calls_after = calls;
    c.allocates_by_design = by_design;
    return c;
  };
  r.allocations->cases = {counted("FP-AW (exact)", 0, false), counted("FP-AW (ipopt)", 5000, true),
                          counted("FS", static_cast<std::uint64_t>(allocations), false)};
  return r;
}

std::map<std::string, std::optional<bool>> met_by_id(const std::vector<BenchTarget>& targets) {
  std::map<std::string, std::optional<bool>> m;
  for (const BenchTarget& t : targets) m[t.id] = t.met;
  return m;
}

}  // namespace

TEST_CASE("the registry gives the step and large-team targets their cases", "[bench]") {
  CHECK(step_target("FS") == 110000.0);
  CHECK(large_team_target("FP-AW") == 1000.0);
  CHECK(large_team_target("FS") == 3000.0);
  const auto met = met_by_id(evaluate_targets(BenchResults{}));
  for (const char* id : {"fs_step", "fp_aw_n50", "fs_n50"}) {
    INFO(id);
    REQUIRE(met.count(id) == 1);
    CHECK(!met.at(id).has_value());  // nothing measured
  }
}

TEST_CASE("targets are met on the good side of every threshold", "[bench]") {
  const auto met = met_by_id(evaluate_targets(results(1.1, 1400, 150, 1.95, true, 0, 150)));
  REQUIRE(met.size() == 8);
  for (const auto& [id, value] : met) {
    INFO(id);
    CHECK(value == true);
  }
}

TEST_CASE("targets are not met on the bad side of every threshold", "[bench]") {
  const auto met = met_by_id(evaluate_targets(results(0.9, 1600, 90, 1.8, true, 3, 250, 0.9)));
  for (const auto& [id, value] : met) {
    INFO(id);
    CHECK(value == false);
  }
  // A fast --jobs 2 with different outputs does not meet its target either.
  CHECK(met_by_id(evaluate_targets(results(1.1, 1400, 150, 1.95, false, 0, 150)))["jobs2_speedup"] == false);
}

TEST_CASE("allocations by design do not count against the no-allocation target", "[bench]") {
  for (const BenchTarget& t : evaluate_targets(results(1.1, 1400, 150, 1.95, true, 0, 150)))
    if (t.id == "no_step_allocation") {
      CHECK(t.met == true);
      CHECK(t.note.find("FP-AW (ipopt): 5000") != std::string::npos);
    }
}

TEST_CASE("targets of sections that did not run are not measured", "[bench]") {
  BenchResults r = results(1.1, 1400, 150, 1.95, true, 0, 150);
  r.experiment.reset();
  r.allocations = AllocationsSection{};
  r.allocations->note = "no counter";
  const auto met = met_by_id(evaluate_targets(r));
  CHECK(!met.at("jobs2_speedup").has_value());
  CHECK(!met.at("peak_memory").has_value());
  CHECK(!met.at("no_step_allocation").has_value());
  CHECK(met.at("fs_step") == true);
}

TEST_CASE("the bench JSON keeps its layout", "[bench]") {
  BenchResults r = results(1.1, 1400, 150, 1.95, true, 0, 150);
  r.targets = evaluate_targets(r);
  const nlohmann::json j = to_json(r);
  CHECK(j.at("schema") == "formbench.bench/1");
  CHECK(j.at("methods").contains("fs_step_kernel"));
  CHECK(j.at("methods").at("cases").at(0).at("steps_per_s").at("median").get<double>() == Approx(0.9 * 1.1 * 110000));
  CHECK(j.at("allocations").at("cases").at(1).at("measured_calls") == 5000);
  CHECK(j.at("targets").size() == 8);
  CHECK(j.at("targets").at(0).at("id") == "fs_step");
}
