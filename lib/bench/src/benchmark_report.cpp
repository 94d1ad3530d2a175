#include "formbench/bench/benchmark_report.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

#include "formbench/bench/sample_summary.hpp"

namespace formbench {
namespace {

/// "median [min - max]" of a summary.
std::string spread(const SampleSummary& s, int decimals) {
  return format_fixed(s.median, decimals) + " [" + format_fixed(s.min, decimals) + " - " + format_fixed(s.max, decimals) +
         "]";
}

/// Left-aligned columns padded to the widest cell.
class TextTable {
 public:
  explicit TextTable(std::vector<std::string> header) { rows_.push_back(std::move(header)); }
  void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  std::string str() const {
    std::vector<std::size_t> width;
    for (const auto& row : rows_) {
      width.resize(std::max(width.size(), row.size()), 0);
      for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
    }
    std::ostringstream out;
    for (std::size_t r = 0; r < rows_.size(); ++r) {
      out << "  ";
      for (std::size_t c = 0; c < rows_[r].size(); ++c) {
        out << rows_[r][c];
        if (c + 1 < rows_[r].size()) out << std::string(width[c] - rows_[r][c].size() + 2, ' ');
      }
      out << "\n";
      if (r == 0) {
        out << "  ";
        for (std::size_t c = 0; c < width.size(); ++c) out << std::string(width[c], '-') << (c + 1 < width.size() ? "  " : "");
        out << "\n";
      }
    }
    return out.str();
  }

 private:
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace

std::string format_bench_report(const BenchResults& r) {
  std::ostringstream out;
  const MachineInfo& m = r.machine;
  out << "formbench bench: median [min - max] of " << r.plan.repeats << " repeats\n";
  out << "machine: " << m.cpu_model << ", " << m.logical_cores << " logical cores, " << m.compiler << ", "
      << m.build_type << " (" << m.cxx_flags << "), load average " << format_fixed(m.load_average_1min, 2)
      << " at start, formbench " << m.git_commit << "\n";

  if (r.methods) {
    const MethodsSection& s = *r.methods;
    out << "\nMethods: whole trials, one thread (" << s.scene << ", " << s.robots << " robots, " << s.steps
        << " steps)\n";
    TextTable t({"method", "steps/s", "us/step"});
    for (const MethodTiming& c : s.cases) t.add({c.label, spread(c.steps_per_s, 0), format_fixed(c.us_per_step, 2)});
    if (s.step_kernel)
      t.add({s.cases[s.step_kernel->case_index].label + " step (ClosedLoopTrial::step)",
             spread(s.step_kernel->steps_per_s, 0), format_fixed(s.step_kernel->us_per_step, 2)});
    out << t.str();
  }

  if (r.allocations) {
    const AllocationsSection& s = *r.allocations;
    out << "\nHeap allocations per step: trial of " << s.warmup_steps + s.measured_steps << " steps minus trial of "
        << s.warmup_steps << " steps\n";
    if (!s.available) {
      out << "  not measured: " << s.note << "\n";
    } else {
      TextTable t({"method", "calls in " + std::to_string(s.measured_steps) + " steps", "bytes", "per step"});
      for (const AllocationCase& c : s.cases)
        t.add({c.counts.label, std::to_string(c.counts.measured_calls()),
               std::to_string(static_cast<std::int64_t>(c.counts.bytes_after) -
                              static_cast<std::int64_t>(c.counts.bytes_before)),
               format_fixed(c.counts.calls_per_step(), 2)});
      out << t.str();
    }
  }

  if (r.certificate) {
    const CertificateSection& s = *r.certificate;
    out << "\nBarrier certificate QP, per call (" << s.calls << " calls of a closed-loop sequence, " << s.obstacles
        << " obstacles of " << s.scene_of_obstacles << ")\n";
    TextTable t({"N", "rows", "warm us", "cold us", "iterations warm/cold", "active rows"});
    for (const CertificateCase& c : s.cases)
      t.add({std::to_string(c.robots), std::to_string(c.rows), spread(c.warm_us, 1), spread(c.cold_us, 1),
             format_fixed(c.warm_mean_iterations, 1) + " / " + format_fixed(c.cold_mean_iterations, 1),
             format_fixed(c.mean_active_rows, 1)});
    out << t.str();
  }

  if (r.planner) {
    const PlannerSection& s = *r.planner;
    out << "\nPlanner (" << s.label << " config: " << s.basis_functions << " basis functions, " << s.adam_iterations
        << " Adam iterations, " << s.fit_mode << " fit of " << s.fit_samples << " samples)\n";
    TextTable t({"call", "us per call"});
    t.add({"FormationPlanner::plan (Adam)", spread(s.plan_us, 1)});
    t.add({"weight fit, exact", spread(s.exact_fit_us, 2)});
    t.add({"weight fit, ipopt", spread(s.ipopt_fit_us, 1)});
    t.add({"ipopt / exact (ratio)", spread(s.ipopt_over_exact, 0)});
    out << t.str();
    out << "  largest weight difference exact vs ipopt: " << s.max_weight_difference
        << "; Ipopt iterations per fit: " << s.ipopt_iterations
        << ", active sets examined by the exact solver: " << s.exact_active_sets_examined << "\n";
  }

  if (r.scaling) {
    const ScalingSection& s = *r.scaling;
    out << "\nScaling: ClosedLoopTrial::step, one thread, " << s.steps << " steps on generated scenes (seed "
        << s.scene_seed << "; " << s.entities_rule << "; FS and AF on the box for N = 4, the grid otherwise)\n";
    std::vector<std::string> header{"N agents", "threats/obstacles"};
    if (!s.sizes.empty())
      for (const ScalingCase& c : s.sizes.front().cases) header.push_back(c.label + " steps/s");
    TextTable t(header);
    for (const ScalingSize& size : s.sizes) {
      std::vector<std::string> row{std::to_string(size.agents),
                                   std::to_string(size.threats) + "/" + std::to_string(size.obstacles)};
      for (const ScalingCase& c : size.cases) row.push_back(spread(c.steps_per_s, 0));
      t.add(row);
    }
    std::vector<std::string> fits{"exponent b of t ~ N^b", ""};
    for (const ScalingFit& f : s.fits) fits.push_back(format_fixed(f.fit.exponent, 2));
    t.add(fits);
    out << t.str();
    out << "\n  Profile: share of the step (planner / certificate / controller / costs / sim / rest), largest first\n";
    TextTable p({"N agents", "method", "us/step", "planner", "certificate", "controller", "costs", "sim", "rest", "largest"});
    auto pct = [](double share) { return format_fixed(100 * share, 0) + "%"; };
    for (const ScalingSize& size : s.sizes)
      for (const ScalingCase& c : size.cases) {
        const PhaseShares& sh = c.shares;
        p.add({std::to_string(size.agents), c.label, format_fixed(c.us_per_step, 1), pct(sh.planner),
               pct(sh.certificate), pct(sh.controller), pct(sh.costs), pct(sh.sim), pct(sh.rest), sh.largest().first});
      }
    out << p.str();
    out << "\n  Planner convergence: Adam steps per plan over the profiled run (mean / p95 / max)\n";
    TextTable a({"N agents", "method", "mean", "p95", "max"});
    for (const ScalingSize& size : s.sizes)
      for (const ScalingCase& c : size.cases) {
        if (!c.adam_iterations) continue;
        a.add({std::to_string(size.agents), c.label, format_fixed(c.adam_iterations->mean, 1),
               std::to_string(c.adam_iterations->p95), std::to_string(c.adam_iterations->max)});
      }
    out << a.str();
  }

  if (r.experiment) {
    const ExperimentSection& s = *r.experiment;
    out << "\nExperiment " << s.config << " (" << s.runs << " runs, " << s.failed_runs << " failed)\n";
    TextTable t({"", "value"});
    t.add({"--jobs 1 wall s", spread(s.jobs1_s, 2)});
    t.add({"--jobs 2 wall s", spread(s.jobs2_s, 2)});
    t.add({"speed-up", spread(s.speedup, 2)});
    t.add({"cores used --jobs 1 / 2 (CPU s / wall s)",
           format_fixed(s.cores_used_jobs1.median, 2) + " / " + format_fixed(s.cores_used_jobs2.median, 2)});
    t.add({"identical outputs", s.identical_outputs ? "yes" : "NO: " + s.first_difference});
    t.add({"peak RSS --jobs 1 / 2 MB", format_fixed(s.peak_rss_mb_jobs1, 1) + " / " + format_fixed(s.peak_rss_mb_jobs2, 1)});
    out << t.str();
  }

  out << "\nTargets\n";
  TextTable t({"target", "measured", "met", "note"});
  for (const BenchTarget& g : r.targets) {
    const std::string met = !g.met ? "n/a" : (*g.met ? "yes" : "NO");
    t.add({g.target, g.measured, met, g.note});
  }
  out << t.str();
  return out.str();
}

}  // namespace formbench
