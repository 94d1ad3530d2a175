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

namespace {

struct ValidateFlags {
  std::vector<std::string> files;
};

int validate_command(const ValidateFlags& f) {
  for (const auto& file : f.files) {
    load_scene(file);
    std::cout << file << ": ok\n";
  }
  return kExitOk;
}

struct ShowFlags {
  std::string file;
};

int show_command(const ShowFlags& f) {
  std::cout << describe_scene(load_scene(f.file));
  return kExitOk;
}

struct GenerateFlags {
  SceneGeneratorOptions scene;
  std::string out, description, seed_text;
  double obstacle_clearance = std::nan("");  // NaN: not given
};

int generate_command(const GenerateFlags& f) {
  SceneGeneratorOptions o = f.scene;
  o.seed = parse_unsigned_flag("--seed", f.seed_text);
  if (!std::isnan(f.obstacle_clearance)) o.obstacle_path_clearance_m = f.obstacle_clearance;
  if (o.name == "generated") o.name = std::filesystem::path(f.out).stem().string();
  if (!is_safe_file_component(o.name)) throw InputError({}, "--name", "must be a plain name, got '" + o.name + "'");
  Scene s;
  try {
    s = generate_scene(o);
  } catch (const std::invalid_argument& e) {
    throw InputError({}, "env generate", e.what());
  }
  if (!f.description.empty()) s.description = f.description + " (" + s.description + ")";
  write_file_atomically(f.out, scene_to_yaml(s));
  load_scene(f.out);  // the file we wrote must load back
  std::cout << "wrote " << f.out << "\n";
  return kExitOk;
}

}  // namespace

void register_env_commands(CLI::App& app, Action& action) {
  CLI::App* env = app.add_subcommand("env", "check, show and generate environment (scene) files");
  env->require_subcommand(1);

  auto [validate, v] = add_command_with_flags(*env, action, &validate_command, "validate", "check scene files; exit 2 on the first bad one");
  validate->add_option("files", v->files, "scene YAML files")->required()->type_name(value::kYaml);

  auto [show, sh] = add_command_with_flags(*env, action, &show_command, "show", "print a summary of a scene file");
  show->add_option("file", sh->file, "scene YAML file")->required()->type_name(value::kYaml);

  auto [gen, g] = add_command_with_flags(*env, action, &generate_command, "generate", "write a seeded paper-style scene");
  SceneGeneratorOptions& o = g->scene;
  gen->add_option("--seed", g->seed_text, "generator seed (a non-negative integer)")->required();
  gen->add_option("--agents", o.agents, "number of agents")->capture_default_str();
  gen->add_option("--threats", o.threats, "number of threats")->capture_default_str();
  gen->add_option("--obstacles", o.obstacles, "number of obstacles")->capture_default_str();
  gen->add_option("--waypoints", o.waypoints, "number of waypoints")->capture_default_str();
  gen->add_option("--clearance", o.path_clearance_m,
                  "min distance of threats/obstacles to the leader's path [m]")->capture_default_str();
  gen->add_option("--obstacle-clearance", g->obstacle_clearance,
                  "min distance of the obstacles alone to the leader's path [m] (default: --clearance)");
  gen->add_option("--threat-max-distance", o.threat_path_max_m,
                  "max distance of the threats to the leader's path [m] (default: no limit)");
  gen->add_option("--obstacle-max-distance", o.obstacle_path_max_m,
                  "max distance of the obstacles to the leader's path [m] (default: no limit)");
  gen->add_option("--grid-spacing", o.grid_spacing_m,
                  "spacing of the agents' start grid when there are not 4 agents [m]")->capture_default_str();
  gen->add_option("--name", o.name, "scene name (default: the output file's stem)");
  gen->add_option("--description", g->description, "free-text description written into the file");
  gen->add_option("--out", g->out, "output YAML file")->required()->type_name(value::kFile);
}

}  // namespace formbench::cli
