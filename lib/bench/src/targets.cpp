#include "formbench/bench/targets.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <tuple>

namespace formbench {
namespace {

std::string format(const char* pattern, double value) {
  char buf[128];
  std::snprintf(buf, sizeof buf, pattern, value);
  return buf;
}

nlohmann::json target(const std::string& id, const std::string& what) {
  return {{"id", id}, {"target", what}, {"measured", "not measured"}, {"met", nullptr}, {"note", ""}};
}

double median_of(const nlohmann::json& summary) { return summary.at("median").get<double>(); }

}  // namespace

nlohmann::json evaluate_targets(const nlohmann::json& r) {
  nlohmann::json out = nlohmann::json::array();

  nlohmann::json fs = target("fs_step", "FS step >= 110,000 steps/s on one core");
  if (r.contains("methods") && r["methods"].contains("fs_step_kernel")) {
    const double rate = median_of(r["methods"]["fs_step_kernel"]["steps_per_s"]);
    fs["measured"] = format("%.0f steps/s", rate);
    fs["met"] = rate >= kTargetFsStepsPerS;
    for (const auto& c : r["methods"]["cases"])
      if (c["kind"] == "fs")
        fs["note"] = format("whole FS trials (run_trial): %.0f steps/s", median_of(c["steps_per_s"]));
  }
  out.push_back(fs);

  nlohmann::json cert = target("certificate_n50", "barrier certificate QP at N = 50 under 1.5 ms per call");
  if (r.contains("certificate")) {
    for (const auto& c : r["certificate"]["cases"]) {
      if (c["robots"] != kTargetCertificateRobots) continue;
      const double warm = median_of(c["warm_us"]);
      cert["measured"] = format("%.0f us (warm start)", warm);
      cert["met"] = warm < kTargetCertificateN50Us;
      cert["note"] = format("cold start: %.0f us", median_of(c["cold_us"]));
    }
  }
  out.push_back(cert);

  nlohmann::json fit = target("exact_vs_ipopt", "exact weights solver >= 100x faster than Ipopt");
  if (r.contains("planner")) {
    const double ratio = median_of(r["planner"]["ipopt_over_exact"]);
    fit["measured"] = format("%.0fx", ratio);
    fit["met"] = ratio >= kTargetExactOverIpopt;
    fit["note"] = format("largest weight difference between the solvers: %.2g",
                         r["planner"]["max_weight_difference"].get<double>());
  }
  out.push_back(fit);

  nlohmann::json jobs = target("jobs2_speedup", "--jobs 2 >= 1.9x faster than --jobs 1, identical results");
  nlohmann::json memory = target("peak_memory", "peak memory of the paper experiment under 200 MB");
  if (r.contains("experiment")) {
    const auto& e = r["experiment"];
    const double speedup = median_of(e["speedup"]);
    const bool identical = e["identical_outputs"].get<bool>();
    jobs["measured"] = format("%.2fx", speedup) + (identical ? ", identical" : ", outputs DIFFER");
    jobs["met"] = speedup >= kTargetJobs2Speedup && identical;
    jobs["note"] = e["config"].get<std::string>() + "; --jobs 2 got " +
                   format("%.2f cores", e["cores_used_jobs2"]["median"].get<double>()) + ", load average at start " +
                   format("%.2f", r.value("/machine/load_average_1min"_json_pointer, -1.0));
    const double peak = std::max(e["peak_rss_mb_jobs1"].get<double>(), e["peak_rss_mb_jobs2"].get<double>());
    memory["measured"] = format("%.1f MB", peak);
    memory["met"] = peak < kTargetPeakMemoryMb;
    memory["note"] = e["config"].get<std::string>() +
                     (e["peak_rss_is_phase_peak"].get<bool>() ? "" : "; lifetime peak of the bench process");
  }
  out.push_back(jobs);

  nlohmann::json alloc = target("no_step_allocation", "no allocation in the per-step hot path of any method");
  if (r.contains("allocations") && r["allocations"]["available"].get<bool>()) {
    std::string allocating, ipopt;
    for (const auto& c : r["allocations"]["cases"]) {
      const std::string label = c["label"];
      const long calls = c["measured_calls"].get<long>();
      if (label.find("ipopt") != std::string::npos) {
        ipopt = label + ": " + std::to_string(calls);
        continue;
      }
      if (calls != 0) allocating += (allocating.empty() ? "" : ", ") + label + " " + std::to_string(calls);
    }
    const std::string window = std::to_string(r["allocations"]["measured_steps"].get<int>()) + " steps";
    alloc["measured"] = allocating.empty() ? "0 in " + window : allocating + " in " + window;
    alloc["met"] = allocating.empty();
    alloc["note"] = ipopt.empty() ? "" : ipopt + " (Ipopt allocates by design; exact is the default solver)";
  } else if (r.contains("allocations")) {
    alloc["note"] = r["allocations"].value("note", "");
  }
  out.push_back(alloc);
  out.push_back(memory);

  // The large team (scaling section): FP-AW and FS at N = 50 agents.
  for (const auto& [id, label, threshold] :
       {std::tuple{"fp_aw_n50", "FP-AW", kTargetLargeTeamFpAwStepsPerS}, std::tuple{"fs_n50", "FS", kTargetLargeTeamFsStepsPerS}}) {
    nlohmann::json t = target(id, std::string(label) + " step at N = 50 agents >= " + format("%.0f", threshold) +
                                      " steps/s on one core");
    if (r.contains("scaling"))
      for (const auto& size : r["scaling"]["sizes"])
        if (size["agents"] == kTargetLargeTeamAgents)
          for (const auto& c : size["cases"])
            if (c["label"] == label) {
              const double rate = median_of(c["steps_per_s"]);
              t["measured"] = format("%.0f steps/s", rate);
              t["met"] = rate >= threshold;
              t["note"] = "largest share: " + c["dominant"].get<std::string>();
            }
    out.push_back(t);
  }
  return out;
}

}  // namespace formbench
