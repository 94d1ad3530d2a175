// formbench bench: performance figures and targets (lib/bench, docs/performance.md).
#include <iostream>

#include "commands.hpp"
#include "option_values.hpp"
#include "formbench/bench/benchmark_report.hpp"
#include "formbench/bench/benchmark_suite.hpp"
#include "formbench/core/atomic_file.hpp"
#include "formbench/core/input_error.hpp"

namespace formbench::cli {

void register_bench_command(CLI::App& app, Action& action) {
  auto* bench = app.add_subcommand("bench", "time every method, the certificate QP, the planner and a whole experiment");
  static bool quick = false;
  static std::string json_file, root;
  static int repeats = 0;
  static std::vector<std::string> only;
  bench->add_flag("--quick", quick, "smaller sizes, 3 repeats and configs/smoke.yaml instead of configs/paper.yaml");
  bench->add_option("--json", json_file, "write every figure to this JSON file")->type_name(value::kFile);
  bench->add_option("--repeats", repeats, "repeat each measurement R times (default 5, 3 with --quick)");
  bench->add_option("--root", root, "repository root (default: found from the current folder)")->type_name(value::kFolder);
  bench->add_option("--only", only, "run only these sections: methods allocations certificate planner scaling experiment")
      ->type_name(value::kBenchSection);
  bench->callback([&action] {
    action = [] {
      BenchOptions o;
      o.quick = quick;
      o.repeats = repeats;
      o.root = root;
      o.sections = only;
      if (repeats < 0) throw InputError({}, "--repeats", "must be >= 1");
      try {
        o.validate();
      } catch (const std::invalid_argument& e) {
        throw InputError({}, "--only", e.what());
      }
      BenchResults results = run_benchmarks(o, std::cerr);
      results.command = "formbench bench";
      if (quick) results.command += " --quick";
      if (repeats > 0) results.command += " --repeats " + std::to_string(repeats);
      for (const std::string& s : only) results.command += " --only " + s;
      std::cout << format_bench_report(results);
      if (!json_file.empty()) write_file_atomically(json_file, to_json(results).dump(2) + "\n");
      const bool diverged = results.experiment && !results.experiment->identical_outputs;
      if (diverged) std::cerr << "formbench bench: --jobs 1 and --jobs 2 wrote different outputs (exit code 1)\n";
      return diverged ? kExitCheckFailed : kExitOk;
    };
  });
}

}  // namespace formbench::cli
