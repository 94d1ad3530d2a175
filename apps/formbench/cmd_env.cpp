// formbench env validate|show|generate
#include <cmath>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "option_values.hpp"
#include "flag_values.hpp"
#include "formbench/core/atomic_file.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/scene/scene_generator.hpp"
#include "formbench/scene/scene_io.hpp"

namespace formbench::cli {

void register_env_commands(CLI::App& app, Action& action) {
  CLI::App* env = app.add_subcommand("env", "check, show and generate environment (scene) files");
  env->require_subcommand(1);

  auto* validate = env->add_subcommand("validate", "check scene files; exit 2 on the first bad one");
  static std::vector<std::string> files;
  validate->add_option("files", files, "scene YAML files")->required()->type_name(value::kYaml);
  validate->callback([&action] {
    action = [] {
      for (const auto& f : files) {
        load_scene(f);
        std::cout << f << ": ok\n";
      }
      return kExitOk;
    };
  });

  auto* show = env->add_subcommand("show", "print a summary of a scene file");
  static std::string show_file;
  show->add_option("file", show_file, "scene YAML file")->required()->type_name(value::kYaml);
  show->callback([&action] {
    action = [] {
      std::cout << describe_scene(load_scene(show_file));
      return kExitOk;
    };
  });

  auto* gen = env->add_subcommand("generate", "write a seeded paper-style scene");
  static SceneGeneratorOptions opts;
  static std::string out, description, seed_text;
  gen->add_option("--seed", seed_text, "generator seed (a non-negative integer)")->required();
  gen->add_option("--agents", opts.agents, "number of agents")->capture_default_str();
  gen->add_option("--threats", opts.threats, "number of threats")->capture_default_str();
  gen->add_option("--obstacles", opts.obstacles, "number of obstacles")->capture_default_str();
  gen->add_option("--waypoints", opts.waypoints, "number of waypoints")->capture_default_str();
  gen->add_option("--clearance", opts.path_clearance_m,
                  "min distance of threats/obstacles to the leader's path [m]")->capture_default_str();
  static double obstacle_clearance = std::nan("");  // NaN: not given
  gen->add_option("--obstacle-clearance", obstacle_clearance,
                  "min distance of the obstacles alone to the leader's path [m] (default: --clearance)");
  gen->add_option("--threat-max-distance", opts.threat_path_max_m,
                  "max distance of the threats to the leader's path [m] (default: no limit)");
  gen->add_option("--obstacle-max-distance", opts.obstacle_path_max_m,
                  "max distance of the obstacles to the leader's path [m] (default: no limit)");
  gen->add_option("--grid-spacing", opts.grid_spacing_m,
                  "spacing of the agents' start grid when there are not 4 agents [m]")->capture_default_str();
  gen->add_option("--name", opts.name, "scene name (default: the output file's stem)");
  gen->add_option("--description", description, "free-text description written into the file");
  gen->add_option("--out", out, "output YAML file")->required()->type_name(value::kFile);
  gen->callback([&action] {
    action = [] {
      SceneGeneratorOptions o = opts;
      o.seed = parse_unsigned_flag("--seed", seed_text);
      if (!std::isnan(obstacle_clearance)) o.obstacle_path_clearance_m = obstacle_clearance;
      if (o.name == "generated") o.name = std::filesystem::path(out).stem().string();
      if (!is_safe_file_component(o.name))
        throw InputError({}, "--name", "must be a plain name, got '" + o.name + "'");
      Scene s;
      try {
        s = generate_scene(o);
      } catch (const std::invalid_argument& e) {
        throw InputError({}, "env generate", e.what());
      }
      if (!description.empty()) s.description = description + " (" + s.description + ")";
      write_file_atomically(out, scene_to_yaml(s));
      load_scene(out);  // the file we wrote must load back
      std::cout << "wrote " << out << "\n";
      return kExitOk;
    };
  });
}

}  // namespace formbench::cli
