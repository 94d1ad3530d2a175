// formbench run | merge | tables | compare
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <optional>
#include <thread>

#include "commands.hpp"
#include "option_values.hpp"
#include "flag_values.hpp"
#include "formbench/core/atomic_file.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/core/join.hpp"
#include "formbench/experiment/run_cache.hpp"
#include "formbench/experiment/compare.hpp"
#include "formbench/experiment/folder_lock.hpp"
#include "formbench/experiment/junit_reports.hpp"
#include "formbench/experiment/output_folder.hpp"
#include "formbench/experiment/trial_runner.hpp"

namespace formbench::cli {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_sigint(int) { g_stop.store(true); }

int default_jobs() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

/// `run --dry-run`: what a run would do, one "key: value" line each (stable for scripts).
void print_run_plan(const Experiment& e, const RunExperimentOptions& o, const RunPlan& p) {
  // A method observing the true cost runs once per true cost (enumerate_runs).
  auto runs_per_trial = [&](const MethodConfig& m) { return m.observes_true_cost ? e.true_costs.size() : 1; };
  std::size_t per_trial = 0;
  for (const MethodConfig& m : e.methods) per_trial += runs_per_trial(m);
  const std::string methods = join(e.methods, ", ", [&](const MethodConfig& m) {
    const std::size_t n = runs_per_trial(m);
    return m.name + (n > 1 ? " x " + std::to_string(n) + " true costs" : "");
  });
  std::cout << "experiment: " << e.name << " (" << e.source_file << ", config digest " << e.digest << ")\n"
            << "runs: " << p.total << " = " << e.environments.size() << " environment(s) x " << e.trials
            << " trial(s) x " << per_trial << " (" << methods << ")\n"
            << "output: " << p.output.string();
  if (p.not_a_folder) std::cout << " (exists and is not a folder: a run would exit 4)";
  else if (!p.folder_exists) std::cout << " (does not exist yet)";
  else if (!p.folder_digest) std::cout << " (exists, no manifest)";
  else if (*p.folder_digest == e.digest) std::cout << " (holds this config)";
  else
    std::cout << " (holds another config, digest " << *p.folder_digest << ": a run "
              << (o.force ? "would replace it (--force)" : "would refuse it without --force") << ")";
  std::cout << "\ndone: " << p.done << " of " << p.total << " (finished records of this config)\n"
            << "to do: " << p.total - p.done << "\n";
  if (o.shard.count > 1) {
    std::cout << "shard " << o.shard.index << "/" << o.shard.count << ": " << p.shard_runs << " run(s), "
              << p.shard_done << " done, " << p.shard_runs - p.shard_done << " to do\n"
              << "shard sizes:";
    for (std::size_t k = 0; k < p.shard_sizes.size(); ++k) std::cout << " " << k << ":" << p.shard_sizes[k];
    std::cout << "\n";
  }
  if (p.busy) std::cout << "in use: by " << describe(*p.busy) << " (a run would exit 5, or wait with --wait)\n";
}

struct RunFlags {
  std::string config;
  int jobs = 0;
  std::vector<std::string> sets;
  std::string out, shard = "0/1", cache;
  bool force = false, quiet = false, wait = false, dry_run = false;
};

int run_command(const RunFlags& f) {
  const Experiment e = load_experiment(f.config, f.sets);
  RunExperimentOptions o;
  o.jobs = f.jobs > 0 ? f.jobs : default_jobs();
  o.shard = parse_shard(f.shard);
  o.force = f.force;
  o.progress = !f.quiet && ::isatty(STDERR_FILENO);
  if (!f.out.empty()) o.output = f.out;
  o.stop = &g_stop;
  o.lock.wait = f.wait;
  if (f.dry_run) {
    print_run_plan(e, o, plan_run(e, o));
    return kExitOk;
  }
  std::signal(SIGINT, on_sigint);
  RunCacheStats cache_stats;
  const RunFunction function = f.cache.empty() ? make_run_function(e)
                                               : cached_run_function(e, make_run_function(e), f.cache, &cache_stats);
  const RunExperimentResult r = run_experiment(e, function, o);
  std::signal(SIGINT, SIG_DFL);
  std::cerr << "formbench run: " << r.batch.ran << " run(s) done, " << r.batch.skipped
            << " already finished, " << r.failed_runs << " failed in " << r.output.string()
            << " (" << r.batch.wall_s << " s)\n";
  if (!f.cache.empty())
    std::cerr << "formbench run: cache " << f.cache << ": " << cache_stats.read << " run(s) read, "
              << cache_stats.stored << " stored, " << cache_stats.damaged << " damaged entr"
              << (cache_stats.damaged == 1 ? "y" : "ies") << " run again\n";
  if (g_stop.load() && r.batch.not_started > 0) {
    std::cerr << "formbench run: interrupted; " << r.batch.not_started
              << " run(s) not started. Resume with the same command: finished runs are kept.\n";
    return kExitInterrupted;
  }
  if (!r.complete) {
    std::cerr << "formbench run: shard " << o.shard.index << "/" << o.shard.count
              << " finished; join the shards with: formbench merge SHARD_DIR... --out DIR\n";
  } else if (!f.quiet) {
    std::cout << tables_to_markdown(*r.tables);
  }
  if (r.failed_runs > 0) {
    std::cerr << "formbench run: " << r.failed_runs
              << " run(s) failed; their reasons are in runs/<id>.json (exit code 1)\n";
    return kExitCheckFailed;
  }
  return kExitOk;
}

struct MergeFlags {
  std::vector<std::string> shards;
  std::string out;
  bool wait = false;
};

int merge_command(const MergeFlags& f) {
  std::vector<std::filesystem::path> dirs(f.shards.begin(), f.shards.end());
  FolderLockOptions lock{"formbench merge"};
  lock.wait = f.wait;
  const Tables t = merge_folders(dirs, f.out, lock);
  std::cout << tables_to_markdown(t);
  return kExitOk;
}

struct TablesFlags {
  std::string folder, zero_rule = "resolution_floor";
  bool wait = false;
};

int tables_command(const TablesFlags& f) {
  const ZeroRule rule = parse_enum_flag<ZeroRule>("--zero-rule", f.zero_rule);
  // The folder's writer may still be adding records: take its lock (a missing folder has no
  // manifest, which tables_from_folder reports).
  std::optional<FolderLock> lock;
  if (std::filesystem::is_directory(f.folder)) {
    FolderLockOptions options{"formbench tables"};
    options.wait = f.wait;
    lock.emplace(f.folder, options);
  }
  const FolderRuns runs = read_folder_runs(f.folder);
  const Tables t = build_tables(runs, rule);
  write_tables(f.folder, t, runs);
  std::cout << tables_to_markdown(t);
  return kExitOk;
}

struct CompareFlags {
  std::string current, baseline;
  double tolerance = 0.05;
  std::string junit;
};

int compare_command(const CompareFlags& f) {
  if (!(f.tolerance >= 0)) throw InputError({}, "--tolerance", "must be >= 0");
  const TablesComparison comparison = compare_cells(read_compared_tables(f.current), read_compared_tables(f.baseline), f.tolerance);
  if (!f.junit.empty()) write_file_atomically(f.junit, junit_to_xml(comparison_to_junit(comparison)));
  std::size_t moves = 0;
  for (const CellComparison& row : comparison.cells)
    for (const std::string& what : row.moves) {
      std::cout << row.true_cost << "," << row.environment << "," << row.method << ": " << what << "\n";
      ++moves;
    }
  if (moves == 0) {
    std::cout << "compare: no cell moved more than " << f.tolerance << "\n";
    return kExitOk;
  }
  std::cout << "compare: " << moves << " cell(s) moved more than " << f.tolerance << "\n";
  return kExitCheckFailed;
}

}  // namespace

void register_run_commands(CLI::App& app, Action& action) {
  auto [run, r] = add_command_with_flags(app, action, &run_command, "run", "run every trial of an experiment and write its tables");
  run->add_option("config", r->config, "experiment YAML (configs/paper.yaml)")->required()->type_name(value::kYaml);
  run->add_option("--jobs,-j", r->jobs, "worker threads (default: all cores)");
  run->add_option("--set", r->sets, "override a value: key.path=value (repeatable)")->type_name(value::kSetting);
  run->add_option("--out", r->out, "output folder (default: the config's output)")->type_name(value::kFolder);
  run->add_option("--shard", r->shard, "run only shard K of N (K/N, 0-based): runs K, K+N, ...");
  run->add_flag("--force", r->force, "replace results of a different config in the output folder");
  run->add_flag("--quiet,-q", r->quiet, "no progress line and no tables on stdout");
  run->add_flag("--wait", r->wait, "when another formbench writes into the output folder, wait for it (checked every second) instead of exiting 5");
  run->add_option("--cache", r->cache, "reuse finished runs from (and store new ones in) this folder, keyed by each run's inputs and the build (docs/results.md)")->type_name(value::kFolder);
  run->add_flag("--dry-run", r->dry_run, "print the runs, those already done in the output folder and the shard split; run and write nothing");

  auto [merge, m] = add_command_with_flags(app, action, &merge_command, "merge", "join shard folders of one config and write the tables");
  merge->add_option("shards", m->shards, "shard output folders")->required()->type_name(value::kFolder);
  merge->add_option("--out", m->out, "merged output folder")->required()->type_name(value::kFolder);
  merge->add_flag("--wait", m->wait, "when another formbench writes into --out, wait for it instead of exiting 5");

  auto [tables, t] = add_command_with_flags(app, action, &tables_command, "tables", "rebuild, write and print the tables (and runs.csv) of an output folder");
  tables->add_option("folder", t->folder, "output folder")->required()->type_name(value::kFolder);
  tables->add_option("--zero-rule", t->zero_rule,
                     "relative cost where a best mean is near 0: resolution_floor (the paper's: the best method "
                     "gets 1, means floored at one event per trial) or lowest_positive (formbench.tables/1)")
      ->capture_default_str()->type_name(value::kZeroRule);
  tables->add_flag("--wait", t->wait, "when another formbench writes into the folder, wait for it instead of exiting 5");

  auto [compare, c] = add_command_with_flags(app, action, &compare_command, "compare", "exit 1 when a relative cost or total moved");
  compare->add_option("current", c->current, "output folder or tables.csv")->required()->type_name(value::kPath);
  compare->add_option("baseline", c->baseline, "output folder or tables.csv")->required()->type_name(value::kPath);
  compare->add_option("--tolerance", c->tolerance,
                      "allowed change: |cur - base| <= tol * max(1, |base|)")->capture_default_str();
  compare->add_option("--junit", c->junit, "also write a JUnit XML report, one test case per row (docs/ci.md)")->type_name(value::kFile);
}

}  // namespace formbench::cli
