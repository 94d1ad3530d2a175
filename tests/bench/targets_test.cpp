// Targets are judged from the benchmark JSON: met on the right side of each threshold, not met
// on the other, and "not measured" when the section did not run.
#include <catch2/catch.hpp>

#include "formbench/bench/targets.hpp"

using namespace formbench;

namespace {

nlohmann::json summary(double median) {
  return {{"median", median}, {"q1", median}, {"q3", median}, {"min", median}, {"max", median}, {"samples", {median}}};
}

nlohmann::json results(double fs_rate, double n50_us, double ratio, double speedup, bool identical,
                       long allocations, double peak_mb, double large_team_factor = 1.1) {
  nlohmann::json r;
  r["scaling"] = {{"sizes",
                   {{{"agents", 50},
                     {"cases",
                      {{{"label", "FP-AW"}, {"steps_per_s", summary(1000 * large_team_factor)}, {"dominant", "planner"}},
                       {{"label", "FS"}, {"steps_per_s", summary(3000 * large_team_factor)}, {"dominant", "certificate"}}}}}}}};
  r["machine"] = {{"load_average_1min", 0.5}};
  r["methods"] = {{"cases", {{{"kind", "fs"}, {"steps_per_s", summary(0.9 * fs_rate)}}}},
                  {"fs_step_kernel", {{"steps_per_s", summary(fs_rate)}}}};
  r["certificate"] = {{"cases",
                       {{{"robots", 20}, {"warm_us", summary(1.0)}, {"cold_us", summary(2.0)}},
                        {{"robots", 50}, {"warm_us", summary(n50_us)}, {"cold_us", summary(2 * n50_us)}}}}};
  r["planner"] = {{"ipopt_over_exact", summary(ratio)}, {"max_weight_difference", 1e-7}};
  r["experiment"] = {{"config", "configs/paper.yaml"}, {"speedup", summary(speedup)},
                     {"cores_used_jobs2", summary(speedup)},
                     {"identical_outputs", identical}, {"peak_rss_mb_jobs1", peak_mb / 2},
                     {"peak_rss_mb_jobs2", peak_mb}, {"peak_rss_is_phase_peak", true}};
  r["allocations"] = {{"available", true},
                      {"measured_steps", 200},
                      {"cases",
                       {{{"label", "FP-AW (exact)"}, {"measured_calls", 0}},
                        {{"label", "FP-AW (ipopt)"}, {"measured_calls", 5000}},
                        {{"label", "FS"}, {"measured_calls", allocations}}}}};
  return r;
}

std::map<std::string, nlohmann::json> met_by_id(const nlohmann::json& targets) {
  std::map<std::string, nlohmann::json> m;
  for (const auto& t : targets) m[t["id"]] = t["met"];
  return m;
}

}  // namespace

TEST_CASE("targets are met on the good side of every threshold", "[bench]") {
  const auto met = met_by_id(evaluate_targets(results(120000, 1400, 150, 1.95, true, 0, 150)));
  REQUIRE(met.size() == 8);
  for (const auto& [id, value] : met) {
    INFO(id);
    CHECK(value == true);
  }
}

TEST_CASE("targets are not met on the bad side of every threshold", "[bench]") {
  const auto met = met_by_id(evaluate_targets(results(100000, 1600, 90, 1.8, true, 3, 250, 0.9)));
  for (const auto& [id, value] : met) {
    INFO(id);
    CHECK(value == false);
  }
  // A fast --jobs 2 with different outputs does not meet its target either.
  CHECK(met_by_id(evaluate_targets(results(120000, 1400, 150, 1.95, false, 0, 150)))["jobs2_speedup"] == false);
}

TEST_CASE("Ipopt's allocations do not count against the no-allocation target", "[bench]") {
  const nlohmann::json targets = evaluate_targets(results(120000, 1400, 150, 1.95, true, 0, 150));
  for (const auto& t : targets)
    if (t["id"] == "no_step_allocation") CHECK(t["note"].get<std::string>().find("ipopt") != std::string::npos);
}

TEST_CASE("targets of sections that did not run are not measured", "[bench]") {
  nlohmann::json r = results(120000, 1400, 150, 1.95, true, 0, 150);
  r.erase("experiment");
  r["allocations"] = {{"available", false}, {"note", "no counter"}};
  const auto met = met_by_id(evaluate_targets(r));
  CHECK(met.at("jobs2_speedup").is_null());
  CHECK(met.at("peak_memory").is_null());
  CHECK(met.at("no_step_allocation").is_null());
  CHECK(met.at("fs_step") == true);
}
