// The FS step kernel times what an FS trial does per step: with no start perturbation it must
// drive the robots exactly as run_trial does with the FS method, and score the same costs.
#include <catch2/catch.hpp>
#include <filesystem>

#include "formbench/bench/fs_step_kernel.hpp"
#include "formbench/bench/method_throughput.hpp"
#include "formbench/methods/trial.hpp"
#include "formbench/scene/scene_io.hpp"

using namespace formbench;
namespace fs = std::filesystem;

TEST_CASE("the FS step kernel reproduces an FS trial step for step", "[bench]") {
  const fs::path root = FORMBENCH_SOURCE_DIR;
  TrialSettings settings;
  settings.perturbation_position_m = 0.0;
  settings.perturbation_heading_rad = 0.0;
  const MethodConfig fs_config = load_method_config((root / "configs/methods/fs.yaml").string());
  for (const char* env : {"environments/env1.yaml", "environments/env3.yaml"}) {
    INFO(env);
    const Scene scene = load_scene(root / env);
    constexpr int kSteps = 400;
    FsStepKernel kernel(scene, *fs_config.parameters, settings);
    for (int k = 0; k < kSteps; ++k) kernel.step();
    TrialRequest request;
    request.steps = kSteps;
    request.seed = 5;
    const nlohmann::json record = run_trial(scene, fs_config, settings, request);
    REQUIRE(record["status"] == "ok");
    const auto& final_poses = record["final_poses"];
    REQUIRE(final_poses.size() == static_cast<std::size_t>(scene.num_robots()));
    for (int i = 0; i < scene.num_robots(); ++i)
      for (int c = 0; c < 3; ++c) CHECK(kernel.poses()(c, i) == final_poses[i][c].get<double>());
    const auto& means = record["means"];
    const double trial_sum =
        kSteps * (means["protection"].get<double>() + means["obstacle"].get<double>() + means["violation"].get<double>());
    CHECK(kernel.cost_sum() == Approx(trial_sum).epsilon(1e-12));
    CHECK(kernel.steps() == kSteps);
    CHECK(kernel.certificate().calls() == kSteps);
    // The leader has moved: the kernel simulated real steps, not a frozen state.
    CHECK((kernel.poses().col(0).head<2>() - scene.leader.head<2>()).norm() > 0.1);
  }
}

TEST_CASE("the FS step kernel needs a four-agent scene", "[bench]") {
  const fs::path root = FORMBENCH_SOURCE_DIR;
  Scene scene = load_scene(root / "environments/env1.yaml");
  scene.agents.pop_back();
  const MethodConfig fs_config = load_method_config((root / "configs/methods/fs.yaml").string());
  CHECK_THROWS_AS(FsStepKernel(scene, *fs_config.parameters, TrialSettings{}), std::invalid_argument);
}

TEST_CASE("benchmark method cases differ only where the bench says", "[bench]") {
  const std::vector<MethodCase> cases = benchmark_method_cases(FORMBENCH_SOURCE_DIR);
  REQUIRE(cases.size() == 5);
  CHECK(cases[0].config.parameters->adaptive.fit.solver == WeightsSolverKind::kExact);
  CHECK(cases[1].config.parameters->adaptive.fit.solver == WeightsSolverKind::kIpopt);
  CHECK(cases[0].observed_true_cost == "protection");
  CHECK(cases[1].observed_true_cost == "protection");
  CHECK(cases[2].config.kind == "fp");
  CHECK(cases[2].observed_true_cost.empty());
  CHECK(cases[3].config.kind == "fs");
  CHECK(cases[4].config.kind == "af");
}
