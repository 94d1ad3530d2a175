#include "formbench/bench/benchmark_report.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

#include "formbench/bench/sample_summary.hpp"

namespace formbench {
namespace {

/// "median [min - max]" of a summary.
std::string spread(const nlohmann::json& s, int decimals) {
  return format_fixed(s["median"].get<double>(), decimals) + " [" + format_fixed(s["min"].get<double>(), decimals) + " - " +
         format_fixed(s["max"].get<double>(), decimals) + "]";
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

std::string format_bench_report(const nlohmann::json& r) {
  std::ostringstream out;
  const auto& m = r["machine"];
  const int repeats = r["plan"]["repeats"].get<int>();
  out << "formbench bench: median [min - max] of " << repeats << " repeats\n";
  out << "machine: " << m["cpu_model"].get<std::string>() << ", " << m["logical_cores"].get<int>()
      << " logical cores, " << m["compiler"].get<std::string>() << ", " << m["build_type"].get<std::string>()
      << " (" << m["cxx_flags"].get<std::string>() << "), load average " << format_fixed(m["load_average_1min"].get<double>(), 2)
      << " at start, formbench " << m["git_commit"].get<std::string>() << "\n";

  if (r.contains("methods")) {
    const auto& s = r["methods"];
    out << "\nMethods: whole trials, one thread (" << s["scene"].get<std::string>() << ", "
        << s["robots"].get<int>() << " robots, " << s["steps"].get<int>() << " steps)\n";
    TextTable t({"method", "steps/s", "us/step"});
    for (const auto& c : s["cases"])
      t.add({c["label"].get<std::string>(), spread(c["steps_per_s"], 0), format_fixed(c["us_per_step"].get<double>(), 2)});
    if (s.contains("fs_step_kernel"))
      t.add({"FS step (ClosedLoopTrial::step)", spread(s["fs_step_kernel"]["steps_per_s"], 0),
             format_fixed(s["fs_step_kernel"]["us_per_step"].get<double>(), 2)});
    out << t.str();
  }

  if (r.contains("allocations")) {
    const auto& s = r["allocations"];
    out << "\nHeap allocations per step: trial of " << s["warmup_steps"].get<int>() + s["measured_steps"].get<int>()
        << " steps minus trial of " << s["warmup_steps"].get<int>() << " steps\n";
    if (!s["available"].get<bool>()) {
      out << "  not measured: " << s["note"].get<std::string>() << "\n";
    } else {
      TextTable t({"method", "calls in " + std::to_string(s["measured_steps"].get<int>()) + " steps", "bytes", "per step"});
      for (const auto& c : s["cases"])
        t.add({c["label"].get<std::string>(), std::to_string(c["measured_calls"].get<long>()),
               std::to_string(c["measured_bytes"].get<long>()), format_fixed(c["calls_per_step"].get<double>(), 2)});
      out << t.str();
    }
  }

  if (r.contains("certificate")) {
    const auto& s = r["certificate"];
    out << "\nBarrier certificate QP, per call (" << s["calls"].get<int>() << " calls of a closed-loop sequence, "
        << s["obstacles"].get<int>() << " obstacles of " << s["scene_of_obstacles"].get<std::string>() << ")\n";
    TextTable t({"N", "rows", "warm us", "cold us", "iterations warm/cold", "active rows"});
    for (const auto& c : s["cases"])
      t.add({std::to_string(c["robots"].get<int>()), std::to_string(c["rows"].get<int>()), spread(c["warm_us"], 1),
             spread(c["cold_us"], 1),
             format_fixed(c["warm_mean_iterations"].get<double>(), 1) + " / " + format_fixed(c["cold_mean_iterations"].get<double>(), 1),
             format_fixed(c["mean_active_rows"].get<double>(), 1)});
    out << t.str();
  }

  if (r.contains("planner")) {
    const auto& s = r["planner"];
    out << "\nPlanner (FP-AW config: " << s["basis_functions"].get<int>() << " basis functions, "
        << s["adam_iterations"].get<int>() << " Adam iterations, " << s["fit_mode"].get<std::string>() << " fit of "
        << s["fit_samples"].get<int>() << " samples)\n";
    TextTable t({"call", "us per call"});
    t.add({"FormationPlanner::plan (Adam)", spread(s["plan_us"], 1)});
    t.add({"weight fit, exact", spread(s["exact_fit_us"], 2)});
    t.add({"weight fit, ipopt", spread(s["ipopt_fit_us"], 1)});
    t.add({"ipopt / exact (ratio)", spread(s["ipopt_over_exact"], 0)});
    out << t.str();
    out << "  largest weight difference exact vs ipopt: " << s["max_weight_difference"].get<double>()
        << "; Ipopt iterations per fit: " << s["ipopt_iterations"].get<int>()
        << ", active sets examined by the exact solver: " << s["exact_active_sets_examined"].get<int>() << "\n";
  }

  if (r.contains("scaling")) {
    const auto& s = r["scaling"];
    out << "\nScaling: ClosedLoopTrial::step, one thread, " << s["steps"].get<int>()
        << " steps on generated scenes (seed " << s["scene_seed"].get<int>() << "; " << s["entities_rule"].get<std::string>()
        << "; FS and AF on the box for N = 4, the grid otherwise)\n";
    std::vector<std::string> header{"N agents", "threats/obstacles"};
    for (const auto& c : s["sizes"][0]["cases"]) header.push_back(c["label"].get<std::string>() + " steps/s");
    TextTable t(header);
    for (const auto& size : s["sizes"]) {
      std::vector<std::string> row{std::to_string(size["agents"].get<int>()),
                                   std::to_string(size["threats"].get<int>()) + "/" + std::to_string(size["obstacles"].get<int>())};
      for (const auto& c : size["cases"]) row.push_back(spread(c["steps_per_s"], 0));
      t.add(row);
    }
    std::vector<std::string> fits{"exponent b of t ~ N^b", ""};
    for (const auto& f : s["fits"]) fits.push_back(format_fixed(f["exponent"].get<double>(), 2));
    t.add(fits);
    out << t.str();
    out << "\n  Profile: share of the step (planner / certificate / controller / costs / sim / rest), largest first\n";
    TextTable p({"N agents", "method", "us/step", "planner", "certificate", "controller", "costs", "sim", "rest", "largest"});
    for (const auto& size : s["sizes"])
      for (const auto& c : size["cases"]) {
        const auto& sh = c["profile_shares"];
        auto pct = [&](const char* k) { return format_fixed(100 * sh[k].get<double>(), 0) + "%"; };
        p.add({std::to_string(size["agents"].get<int>()), c["label"].get<std::string>(),
               format_fixed(c["us_per_step"].get<double>(), 1), pct("planner"), pct("certificate"), pct("controller"),
               pct("costs"), pct("sim"), pct("rest"), c["dominant"].get<std::string>()});
      }
    out << p.str();
    out << "\n  Planner convergence: Adam steps per plan over the profiled run (mean / p95 / max)\n";
    TextTable a({"N agents", "method", "mean", "p95", "max"});
    for (const auto& size : s["sizes"])
      for (const auto& c : size["cases"]) {
        if (!c.contains("adam_iterations")) continue;
        const auto& it = c["adam_iterations"];
        a.add({std::to_string(size["agents"].get<int>()), c["label"].get<std::string>(),
               format_fixed(it["mean"].get<double>(), 1), std::to_string(it["p95"].get<int>()),
               std::to_string(it["max"].get<int>())});
      }
    out << a.str();
  }

  if (r.contains("experiment")) {
    const auto& s = r["experiment"];
    out << "\nExperiment " << s["config"].get<std::string>() << " (" << s["runs"].get<int>() << " runs, "
        << s["failed_runs"].get<int>() << " failed)\n";
    TextTable t({"", "value"});
    t.add({"--jobs 1 wall s", spread(s["jobs1_s"], 2)});
    t.add({"--jobs 2 wall s", spread(s["jobs2_s"], 2)});
    t.add({"speed-up", spread(s["speedup"], 2)});
    t.add({"cores used --jobs 1 / 2 (CPU s / wall s)",
           format_fixed(s["cores_used_jobs1"]["median"].get<double>(), 2) + " / " +
               format_fixed(s["cores_used_jobs2"]["median"].get<double>(), 2)});
    t.add({"identical outputs", s["identical_outputs"].get<bool>() ? "yes" : "NO: " + s.value("first_difference", std::string())});
    t.add({"peak RSS --jobs 1 / 2 MB", format_fixed(s["peak_rss_mb_jobs1"].get<double>(), 1) + " / " +
                                          format_fixed(s["peak_rss_mb_jobs2"].get<double>(), 1)});
    out << t.str();
  }

  out << "\nTargets\n";
  TextTable t({"target", "measured", "met", "note"});
  for (const auto& g : r["targets"]) {
    const std::string met = g["met"].is_null() ? "n/a" : (g["met"].get<bool>() ? "yes" : "NO");
    t.add({g["target"].get<std::string>(), g["measured"].get<std::string>(), met, g["note"].get<std::string>()});
  }
  out << t.str();
  return out.str();
}

}  // namespace formbench
