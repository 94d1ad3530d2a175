// formbench trial: one trial of one method in one scene, summary as JSON on stdout; or, with
// --from DIR --run ID, the replay of one run of an output folder (replay.hpp).
#include <chrono>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "option_values.hpp"
#include "flag_values.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/core/join.hpp"
#include "formbench/core/random.hpp"
#include "formbench/core/yaml_reader.hpp"
#include "formbench/costs/true_costs.hpp"
#include "formbench/experiment/experiment_config.hpp"
#include "formbench/experiment/replay.hpp"
#include "formbench/experiment/run_record.hpp"
#include "formbench/methods/trial.hpp"
#include "formbench/scene/scene_io.hpp"

namespace formbench::cli {

namespace {

struct TrialFlags {
  std::string env, method, true_cost, trace, experiment, from, run_id;
  std::string seed_text = "1";
  int steps = 3000;
  bool brief = false;
  std::vector<std::string> sets;
  std::vector<const CLI::Option*> replaced_by_from;  ///< what a replay's manifest sets
};

void check_trace_folder(const std::string& trace) {
  if (trace.empty()) return;
  const auto parent = std::filesystem::absolute(trace).parent_path();
  if (!std::filesystem::is_directory(parent))
    throw InputError({trace}, "--trace", "the folder of the trace file does not exist");
}

int replay_command(const TrialFlags& f) {
  for (const CLI::Option* o : f.replaced_by_from)
    if (o->count() > 0) throw InputError({}, o->get_name(), "cannot be given with --from: the run's manifest sets it");
  check_trace_folder(f.trace);
  const ReplayResult r = replay_run(f.from, f.run_id, f.trace);
  if (r.equal()) {
    std::cout << "replayed " << r.run_id << ": " << r.means_compared << " means equal"
              << (r.recorded_ok ? "" : " (failed as recorded)") << "\n";
    return kExitOk;
  }
  for (const ReplayDifference& d : r.differences)
    std::cout << d.field << ": record " << d.recorded << ", replay " << d.replayed << "\n";
  std::cout << "replay of " << r.run_id << " differs from its record in " << r.differences.size() << " field(s)\n";
  return kExitCheckFailed;
}

int trial_command(const TrialFlags& f) {
  if (!f.from.empty()) return replay_command(f);
  if (f.env.empty()) throw InputError({}, "--env", "is required (or replay a run: --from DIR --run ID)");
  if (f.method.empty()) throw InputError({}, "--method", "is required (or replay a run: --from DIR --run ID)");
  const std::uint64_t seed = parse_unsigned_flag("--seed", f.seed_text);
  const Scene scene = load_scene(f.env);
  std::vector<std::pair<std::string, std::string>> overrides;
  for (const auto& s : f.sets) overrides.push_back(parse_override(s));
  const MethodConfig m = load_method_config(f.method, overrides);
  if (f.steps < 1) throw InputError({}, "--steps", "must be >= 1");
  if (m.observes_true_cost) {
    const std::vector<std::string> names = true_cost_names();
    const std::string list = join(names, "|");
    if (f.true_cost.empty())
      throw InputError({m.source_file}, "--true-cost",
                       "method '" + m.name + "' observes a true cost: give --true-cost " + list);
    if (std::find(names.begin(), names.end(), f.true_cost) == names.end())
      throw InputError({}, "--true-cost", "unknown true cost '" + f.true_cost + "' (known: " + list + ")");
  }
  check_trace_folder(f.trace);
  const TrialSettings settings = f.experiment.empty() ? TrialSettings{} : load_experiment(f.experiment).trial;
  TrialRequest request;
  request.steps = f.steps;
  request.seed = seed;
  request.observed_true_cost = m.observes_true_cost ? f.true_cost : "";
  request.trace_csv = f.trace;
  const auto t0 = std::chrono::steady_clock::now();
  const TrialResult result = run_trial(scene, m, settings, request);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (f.brief) {
    std::cout << scene.name << " " << m.name << " seed " << seed << ": " << result.brief() << "\n";
  } else {
    // The fields of a run record (run_record.hpp; this trial has no run id or config digest).
    RunSpec spec;
    spec.environment_name = scene.name;
    spec.method_name = m.name;
    spec.true_cost = request.observed_true_cost.empty() ? CostSelector::every() : CostSelector::one(request.observed_true_cost);
    spec.seed = seed;
    nlohmann::json out = to_json(make_run_record(spec, result));
    out["kind"] = m.kind;
    out["wall_s"] = wall;
    out["steps_per_s"] = wall > 0 ? f.steps / wall : 0.0;
    std::cout << out.dump(2) << "\n";
  }
  return result.ok() ? kExitOk : kExitCheckFailed;
}

}  // namespace

void register_trial_command(CLI::App& app, Action& action) {
  auto [trial, f] = add_command_with_flags(app, action, &trial_command, "trial", "run one trial and print its JSON summary");
  // What --from replaces (checked when it runs: CLI11's excludes() would print on every line of the help).
  f->replaced_by_from = {
      trial->add_option("--env", f->env, "scene YAML (required unless --from)")->type_name(value::kYaml),
      trial->add_option("--method", f->method, "method YAML (configs/methods/*.yaml; required unless --from)")->type_name(value::kYaml),
      trial->add_option("--true-cost", f->true_cost,
                        "the true cost a method like FP-AW observes: " + join(true_cost_names()))->type_name(value::kTrueCost),
      trial->add_option("--seed", f->seed_text, "trial seed (a non-negative integer)")->capture_default_str(),
      trial->add_option("--steps", f->steps, "simulation steps")->capture_default_str(),
      trial->add_option("--set", f->sets, "override a method value: key.path=value (repeatable)")->type_name(value::kSetting),
      trial->add_option("--experiment", f->experiment,
                        "take the leader, true-cost and perturbation settings of this experiment file")->type_name(value::kYaml),
      trial->add_flag("--brief", f->brief, "print a one-line report instead of the JSON summary")};
  trial->add_option("--trace", f->trace, "write one CSV row per step to this file")->type_name(value::kFile);
  auto* from_option = trial->add_option(
      "--from", f->from, "replay a run of this output folder from its manifest and check its means bit for bit")->type_name(value::kFolder);
  auto* run_option = trial->add_option("--run", f->run_id, "the run id to replay (runs/<id>.json of --from)");
  from_option->needs(run_option);
  run_option->needs(from_option);
}

}  // namespace formbench::cli
