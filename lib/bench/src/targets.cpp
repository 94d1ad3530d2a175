#include "formbench/bench/targets.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "formbench/core/join.hpp"
#include "formbench/core/printf_text.hpp"
#include "formbench/methods/method_registry.hpp"

namespace formbench {
namespace {

/// "110,000": a whole number with thousands separators, as the targets are written.
std::string grouped(double value) {
  std::string digits = printf_text("%.0f", value), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

}  // namespace

std::vector<BenchTarget> evaluate_targets(const BenchResults& r) {
  std::vector<BenchTarget> out;

  // The step targets of the registered bench cases (FS), measured or not.
  for (const MethodKind& kind : method_registry())
    for (const MethodBenchCase& listed : kind.bench.cases) {
      if (listed.step_target_steps_per_s <= 0) continue;
      BenchTarget t{bench_case_id(listed.label) + "_step",
                    listed.label + " step >= " + grouped(listed.step_target_steps_per_s) + " steps/s on one core"};
      if (r.methods && r.methods->step_kernel && r.methods->cases[r.methods->step_kernel->case_index].label == listed.label) {
        const StepKernelTiming& k = *r.methods->step_kernel;
        const MethodTiming& whole = r.methods->cases[k.case_index];
        t.measured = printf_text("%.0f steps/s", k.steps_per_s.median);
        t.met = k.steps_per_s.median >= k.target_steps_per_s;
        t.note = "whole " + whole.label + printf_text(" trials (run_trial): %.0f steps/s", whole.steps_per_s.median);
      }
      out.push_back(t);
    }

  BenchTarget cert{"certificate_n50", "barrier certificate QP at N = 50 under 1.5 ms per call"};
  if (r.certificate) {
    for (const CertificateCase& c : r.certificate->cases) {
      if (c.robots != kTargetCertificateRobots) continue;
      cert.measured = printf_text("%.0f us (warm start)", c.warm_us.median);
      cert.met = c.warm_us.median < kTargetCertificateN50Us;
      cert.note = printf_text("cold start: %.0f us", c.cold_us.median);
    }
  }
  out.push_back(cert);

  BenchTarget fit{"exact_vs_ipopt", "exact weights solver >= 100x faster than Ipopt"};
  if (r.planner) {
    const double ratio = r.planner->ipopt_over_exact.median;
    fit.measured = printf_text("%.0fx", ratio);
    fit.met = ratio >= kTargetExactOverIpopt;
    fit.note = printf_text("largest weight difference between the solvers: %.2g", r.planner->max_weight_difference);
  }
  out.push_back(fit);

  BenchTarget jobs{"jobs2_speedup", "--jobs 2 >= 1.9x faster than --jobs 1, identical results"};
  BenchTarget memory{"peak_memory", "peak memory of the paper experiment under 200 MB"};
  if (r.experiment) {
    const ExperimentSection& e = *r.experiment;
    const double speedup = e.speedup.median;
    jobs.measured = printf_text("%.2fx", speedup) + (e.identical_outputs ? ", identical" : ", outputs DIFFER");
    jobs.met = speedup >= kTargetJobs2Speedup && e.identical_outputs;
    jobs.note = e.config + "; --jobs 2 got " + printf_text("%.2f cores", e.cores_used_jobs2.median) +
                ", load average at start " + printf_text("%.2f", r.machine.load_average_1min);
    const double peak = std::max(e.peak_rss_mb_jobs1, e.peak_rss_mb_jobs2);
    memory.measured = printf_text("%.1f MB", peak);
    memory.met = peak < kTargetPeakMemoryMb;
    memory.note = e.config + (e.peak_rss_is_phase_peak ? "" : "; lifetime peak of the bench process");
  }
  out.push_back(jobs);

  BenchTarget alloc{"no_step_allocation", "no allocation in the per-step hot path of any method"};
  if (r.allocations && r.allocations->available) {
    std::vector<std::string> allocating_cases, by_design_cases;
    for (const AllocationCase& c : r.allocations->cases) {
      const std::string calls = std::to_string(c.counts.measured_calls());
      if (c.allocates_by_design) by_design_cases.push_back(c.counts.label + ": " + calls);
      else if (c.counts.measured_calls() != 0) allocating_cases.push_back(c.counts.label + " " + calls);
    }
    const std::string allocating = join(allocating_cases), by_design = join(by_design_cases);
    const std::string window = std::to_string(r.allocations->measured_steps) + " steps";
    alloc.measured = allocating.empty() ? "0 in " + window : allocating + " in " + window;
    alloc.met = allocating.empty();
    alloc.note = by_design.empty() ? "" : by_design + " (Ipopt allocates by design; exact is the default solver)";
  } else if (r.allocations) {
    alloc.note = r.allocations->note;
  }
  out.push_back(alloc);
  out.push_back(memory);

  // The large team (scaling section): each scaling case with a target, at N = 50 agents.
  for (const MethodKind& kind : method_registry())
    for (const MethodScalingCase& listed : kind.bench.scaling) {
      if (listed.large_team_target_steps_per_s <= 0) continue;
      BenchTarget t{bench_case_id(listed.label) + "_n50", listed.label + " step at N = 50 agents >= " +
                                                     printf_text("%.0f", listed.large_team_target_steps_per_s) +
                                                     " steps/s on one core"};
      if (r.scaling)
        for (const ScalingSize& size : r.scaling->sizes)
          if (size.agents == kTargetLargeTeamAgents)
            for (const ScalingCase& c : size.cases)
              if (c.label == listed.label) {
                t.measured = printf_text("%.0f steps/s", c.steps_per_s.median);
                t.met = c.steps_per_s.median >= listed.large_team_target_steps_per_s;
                t.note = "largest share: " + c.shares.largest().first;
              }
      out.push_back(t);
    }
  return out;
}

}  // namespace formbench
