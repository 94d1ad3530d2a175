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

void register_trial_command(CLI::App& app, Action& action) {
  auto* trial = app.add_subcommand("trial", "run one trial and print its JSON summary");
  static std::string env, method, true_cost, trace, experiment, from, run_id;
  static std::string seed_text = "1";
  static int steps = 3000;
  static bool brief = false;
  static std::vector<std::string> sets;
  const std::string cost_list = join(true_cost_names());
  auto* env_option = trial->add_option("--env", env, "scene YAML (required unless --from)")->type_name(value::kYaml);
  auto* method_option = trial->add_option("--method", method, "method YAML (configs/methods/*.yaml; required unless --from)")
                            ->type_name(value::kYaml);
  // What --from replaces (checked in the callback: CLI11's excludes() would print on every line of the help).
  static std::vector<CLI::Option*> own_options;
  own_options = {
      env_option, method_option,
      trial->add_option("--true-cost", true_cost, "the true cost a method like FP-AW observes: " + cost_list)
          ->type_name(value::kTrueCost),
      trial->add_option("--seed", seed_text, "trial seed (a non-negative integer)")->capture_default_str(),
      trial->add_option("--steps", steps, "simulation steps")->capture_default_str(),
      trial->add_option("--set", sets, "override a method value: key.path=value (repeatable)")->type_name(value::kSetting),
      trial->add_option("--experiment", experiment,
                        "take the leader, true-cost and perturbation settings of this experiment file")
          ->type_name(value::kYaml),
      trial->add_flag("--brief", brief, "print a one-line report instead of the JSON summary")};
  trial->add_option("--trace", trace, "write one CSV row per step to this file")->type_name(value::kFile);
  auto* from_option = trial->add_option(
      "--from", from, "replay a run of this output folder from its manifest and check its means bit for bit")
      ->type_name(value::kFolder);
  auto* run_option = trial->add_option("--run", run_id, "the run id to replay (runs/<id>.json of --from)");
  from_option->needs(run_option);
  run_option->needs(from_option);
  trial->callback([&action] {
    action = [] {
      auto check_trace_folder = [] {
        if (trace.empty()) return;
        const auto parent = std::filesystem::absolute(trace).parent_path();
        if (!std::filesystem::is_directory(parent))
          throw InputError({trace}, "--trace", "the folder of the trace file does not exist");
      };
      if (!from.empty()) {
        for (const CLI::Option* o : own_options)
          if (o->count() > 0)
            throw InputError({}, o->get_name(), "cannot be given with --from: the run's manifest sets it");
        check_trace_folder();
        const ReplayResult r = replay_run(from, run_id, trace);
        if (r.equal()) {
          std::cout << "replayed " << r.run_id << ": " << r.means_compared << " means equal"
                    << (r.recorded_ok ? "" : " (failed as recorded)") << "\n";
          return kExitOk;
        }
        for (const ReplayDifference& d : r.differences)
          std::cout << d.field << ": record " << d.recorded << ", replay " << d.replayed << "\n";
        std::cout << "replay of " << r.run_id << " differs from its record in " << r.differences.size()
                  << " field(s)\n";
        return kExitCheckFailed;
      }
      if (env.empty()) throw InputError({}, "--env", "is required (or replay a run: --from DIR --run ID)");
      if (method.empty()) throw InputError({}, "--method", "is required (or replay a run: --from DIR --run ID)");
      const std::uint64_t seed = parse_unsigned_flag("--seed", seed_text);
      const Scene scene = load_scene(env);
      std::vector<std::pair<std::string, std::string>> overrides;
      for (const auto& s : sets) overrides.push_back(parse_override(s));
      const MethodConfig m = load_method_config(method, overrides);
      if (steps < 1) throw InputError({}, "--steps", "must be >= 1");
      if (m.observes_true_cost) {
        const std::vector<std::string> names = true_cost_names();
        const std::string list = join(names, "|");
        if (true_cost.empty())
          throw InputError({m.source_file}, "--true-cost",
                           "method '" + m.name + "' observes a true cost: give --true-cost " + list);
        if (std::find(names.begin(), names.end(), true_cost) == names.end())
          throw InputError({}, "--true-cost", "unknown true cost '" + true_cost + "' (known: " + list + ")");
      }
      check_trace_folder();
      const TrialSettings settings = experiment.empty() ? TrialSettings{} : load_experiment(experiment).trial;
      TrialRequest request;
      request.steps = steps;
      request.seed = seed;
      request.observed_true_cost = m.observes_true_cost ? true_cost : "";
      request.trace_csv = trace;
      const auto t0 = std::chrono::steady_clock::now();
      const TrialResult result = run_trial(scene, m, settings, request);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (brief) {
        std::cout << scene.name << " " << m.name << " seed " << seed << ": " << result.brief() << "\n";
      } else {
        // The fields of a run record (run_record.hpp; this trial has no run id or config digest).
        RunSpec spec;
        spec.environment_name = scene.name;
        spec.method_name = m.name;
        spec.true_cost = request.observed_true_cost.empty() ? kAllTrueCosts : request.observed_true_cost;
        spec.seed = seed;
        nlohmann::json out = to_json(make_run_record(spec, result));
        out["kind"] = m.kind;
        out["wall_s"] = wall;
        out["steps_per_s"] = wall > 0 ? steps / wall : 0.0;
        std::cout << out.dump(2) << "\n";
      }
      return result.ok() ? kExitOk : kExitCheckFailed;
    };
  });
}

}  // namespace formbench::cli
