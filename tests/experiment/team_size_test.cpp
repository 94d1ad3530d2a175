// Teams of any size (issue 15): generated scenes of 1 to 50 agents, FS and AF on the grid shape,
// FP and FP-AW unchanged; short trials run, the certificate keeps FS and AF free of Robotarium
// collisions, and the records are byte-identical across --jobs.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "scratch_folder.hpp"
#include "source_dir.hpp"
#include "formbench/core/atomic_file.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/core/join.hpp"
#include "formbench/experiment/output_folder.hpp"
#include "formbench/experiment/trial_runner.hpp"
#include "formbench/methods/method_config.hpp"
#include "formbench/methods/trial.hpp"
#include "formbench/scene/scene_generator.hpp"
#include "formbench/scene/scene_io.hpp"

using namespace formbench;
namespace fs = std::filesystem;

namespace {

fs::path fresh_team_dir(const std::string& name) { return scratch_folder("team", name); }

Scene team_scene(int agents, std::uint64_t seed) {
  return generate_scene(scaled_team_options(agents, seed, "team"));
}

/// A copy of a shipped method config with `extra` YAML lines appended, written into `dir`.
fs::path method_file(const fs::path& dir, const std::string& shipped, const std::string& extra) {
  const fs::path out = dir / fs::path(shipped).filename();
  write_file_atomically(out, read_file(kSource / "configs/methods" / shipped) + extra);
  return out;
}

/// An experiment of the given scenes and methods, `steps` steps, one trial, scored on protection.
fs::path experiment_file(const fs::path& dir, const std::vector<int>& agents,
                         const std::vector<std::string>& methods, int steps) {
  const std::string envs = join(agents, ", ", [&](int n) {
    const fs::path scene = dir / ("team" + std::to_string(n) + ".yaml");
    write_file_atomically(scene, scene_to_yaml(team_scene(n, 300 + n)));
    return scene.filename().string();
  });
  const std::string list = join(methods);
  const fs::path file = dir / "teams.yaml";
  write_file_atomically(file, "name: teams\nseed: 15\nsteps: " + std::to_string(steps) +
                                  "\ntrials: 1\nenvironments: [" + envs + "]\nmethods: [" + list +
                                  "]\ntrue_costs: [protection]\noutput: out\n");
  return file;
}

const std::string kGrid = "shape: {kind: grid}\n";

RunExperimentResult run_team_into(const Experiment& e, const fs::path& out, int jobs) {
  RunExperimentOptions o;
  o.jobs = jobs;
  o.output = out;
  return run_experiment(e, make_run_function(e), o);
}
}  // namespace

TEST_CASE("the generator places teams of 1 to 50 agents or says why not", "[scene][generator][team]") {
  for (int n : {1, 2, 3, 8, 20, 50}) {
    INFO("agents " << n);
    const Scene s = team_scene(n, 40 + n);
    REQUIRE_NOTHROW(validate_scene(s));
    CHECK(s.num_agents() == n);
    CHECK(static_cast<int>(s.threats.size()) == scaled_entity_count(n));
    CHECK(s.generator["grid_spacing_m"] == 0.2);
  }
  SceneGeneratorOptions too_many;
  too_many.agents = 120;
  CHECK_THROWS_WITH(generate_scene(too_many), Catch::Contains("cannot place 120 agents"));
  SceneGeneratorOptions crowded;
  crowded.agents = 50;
  crowded.threats = 60;
  CHECK_THROWS_WITH(generate_scene(crowded), Catch::Contains("cannot place the threats"));
}

TEST_CASE("teams of 2 to 50 run FS, AF, FP and FP-AW, the certificate keeps FS and AF collision-free, "
          "records are identical across --jobs", "[experiment][team]") {
  const fs::path dir = fresh_team_dir("teams");
  const std::vector<std::string> methods = {
      method_file(dir, "fs.yaml", kGrid).filename().string(), method_file(dir, "af.yaml", kGrid).filename().string(),
      method_file(dir, "fp.yaml", "").filename().string(), method_file(dir, "fp-aw.yaml", "").filename().string()};
  const Experiment e = load_experiment(experiment_file(dir, {2, 8, 20, 50}, methods, 200), {});
  const auto one = run_team_into(e, dir / "jobs1", 1);
  REQUIRE(one.complete);
  CHECK(one.failed_runs == 0);
  int shape_runs = 0;
  for (const auto& entry : fs::directory_iterator(dir / "jobs1" / "runs")) {
    const nlohmann::json record = nlohmann::json::parse(read_file(entry.path()));
    INFO(entry.path().filename().string() << ": " << record.value("reason", ""));
    CHECK(record["status"] == "ok");
    const std::string method = record["method"];
    if (method == "FS" || method == "AF") {
      CHECK(record["safety"]["collision"] == 0);
      CHECK(record["method_summary"]["certificate"]["calls"] == 200);
      ++shape_runs;
    }
  }
  CHECK(shape_runs == 8);
  const auto two = run_team_into(e, dir / "jobs2", 2);
  REQUIRE(two.complete);
  for (const auto& entry : fs::directory_iterator(dir / "jobs1" / "runs")) {
    INFO(entry.path().filename().string());
    CHECK(read_file(entry.path()) == read_file(dir / "jobs2" / "runs" / entry.path().filename()));
  }
  CHECK(read_file(dir / "jobs1" / "tables.json") == read_file(dir / "jobs2" / "tables.json"));
}

TEST_CASE("a single agent runs FS, FP and FP-AW, AF refuses it at load with the reason", "[experiment][team]") {
  const fs::path dir = fresh_team_dir("single");
  const std::string fs_grid = method_file(dir, "fs.yaml", kGrid).filename().string();
  const std::string af_grid = method_file(dir, "af.yaml", kGrid).filename().string();
  const std::string fp = method_file(dir, "fp.yaml", "").filename().string();
  const std::string fp_aw = method_file(dir, "fp-aw.yaml", "").filename().string();
  const Experiment e = load_experiment(experiment_file(dir, {1}, {fs_grid, fp, fp_aw}, 200), {});
  const auto result = run_team_into(e, dir / "out", 1);
  REQUIRE(result.complete);
  CHECK(result.failed_runs == 0);
  const nlohmann::json fs_record = nlohmann::json::parse(read_file(dir / "out/runs/team1__FS__all__t0.json"));
  CHECK(fs_record["safety"]["collision"] == 0);

  const fs::path refused = experiment_file(dir, {1}, {af_grid}, 200);
  CHECK_THROWS_AS(load_experiment(refused, {}), InputError);
  CHECK_THROWS_WITH(load_experiment(refused, {}), Catch::Contains("method 'AF' cannot run in environment 'team1'") &&
                                                      Catch::Contains("at least 2 agents"));
}

TEST_CASE("the box shape refuses a team that is not 4 agents, at load, naming the fix", "[experiment][team]") {
  const fs::path dir = fresh_team_dir("box");
  const std::string fs_box = method_file(dir, "fs.yaml", "").filename().string();
  const fs::path file = experiment_file(dir, {8}, {fs_box}, 10);
  CHECK_THROWS_WITH(load_experiment(file, {}), Catch::Contains("the box shape needs exactly 4 agents") &&
                                                   Catch::Contains("ring or grid"));
}

