// formbench bench: performance figures and targets (lib/bench, docs/performance.md).
#include <iostream>

#include "commands.hpp"
#include "option_values.hpp"
#include "formbench/bench/benchmark_report.hpp"
#include "formbench/bench/benchmark_suite.hpp"
#include "formbench/core/atomic_file.hpp"
#include "formbench/core/input_error.hpp"

namespace formbench::cli {

namespace {

struct BenchFlags {
  bool quick = false;
  std::string json_file, root;
  int repeats = 0;
  std::vector<std::string> only;
};

int bench_command(const BenchFlags& f) {
  BenchOptions o;
  o.quick = f.quick;
  o.repeats = f.repeats;
  o.root = f.root;
  o.sections = f.only;
  if (f.repeats < 0) throw InputError({}, "--repeats", "must be >= 1");
  try {
    o.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError({}, "--only", e.what());
  }
  BenchResults results = run_benchmarks(o, std::cerr);
  results.command = "formbench bench";
  if (f.quick) results.command += " --quick";
  if (f.repeats > 0) results.command += " --repeats " + std::to_string(f.repeats);
  for (const std::string& s : f.only) results.command += " --only " + s;
  std::cout << format_bench_report(results);
  if (!f.json_file.empty()) write_file_atomically(f.json_file, to_json(results).dump(2) + "\n");
  const bool diverged = results.experiment && !results.experiment->identical_outputs;
  if (diverged) std::cerr << "formbench bench: --jobs 1 and --jobs 2 wrote different outputs (exit code 1)\n";
  return diverged ? kExitCheckFailed : kExitOk;
}

}  // namespace

void register_bench_command(CLI::App& app, Action& action) {
  auto [bench, f] = add_command_with_flags(app, action, &bench_command, "bench",
                                "time every method, the certificate QP, the planner and a whole experiment");
  bench->add_flag("--quick", f->quick, "smaller sizes, 3 repeats and configs/smoke.yaml instead of configs/paper.yaml");
  bench->add_option("--json", f->json_file, "write every figure to this JSON file")->type_name(value::kFile);
  bench->add_option("--repeats", f->repeats, "repeat each measurement R times (default 5, 3 with --quick)");
  bench->add_option("--root", f->root, "repository root (default: found from the current folder)")->type_name(value::kFolder);
  bench->add_option("--only", f->only, "run only these sections: methods allocations certificate planner scaling experiment")->type_name(value::kBenchSection);
}

}  // namespace formbench::cli
