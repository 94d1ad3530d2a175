// The planner's convergence settings inside a trial (docs/notes/adam_stopping.md): the probe is a
// pure diagnostic (the robots' trajectory is bit-identical with it on or off), the trace and the
// run record carry the Adam steps per plan, and an early stop takes fewer steps than the cap.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "source_dir.hpp"
#include "formbench/methods/method_config.hpp"
#include "formbench/methods/trial.hpp"
#include "formbench/methods/trial_result.hpp"
#include "formbench/methods/trial_settings.hpp"
#include "formbench/scene/scene_io.hpp"

using namespace formbench;
namespace fs = std::filesystem;

namespace {

TrialResult fp_aw_trial(const std::vector<std::pair<std::string, std::string>>& sets, const std::string& trace = "") {
  const Scene scene = load_scene(kSource / "environments/env1.yaml");
  const MethodConfig method = load_method_config((kSource / "configs/methods/fp-aw.yaml").string(), sets);
  TrialRequest request;
  request.steps = 120;
  request.seed = 7;
  request.observed_true_cost = "protection";
  request.trace_csv = trace;
  return run_trial(scene, method, TrialSettings{}, request);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
  return out;
}

}  // namespace

TEST_CASE("the convergence probe leaves the trial bit-identical and traces its gap", "[planner][probe]") {
  const fs::path dir = fs::temp_directory_path() / ("formbench-probe-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::vector<std::pair<std::string, std::string>> stop = {{"planner.adam.tolerance_m", "0.0005"},
                                                                  {"planner.adam.patience", "3"}};
  std::vector<std::pair<std::string, std::string>> probed = stop;
  probed.emplace_back("planner.convergence_probe_iterations", "100");
  const TrialResult plain = fp_aw_trial(stop);
  const TrialResult with_probe = fp_aw_trial(probed, (dir / "trace.csv").string());
  REQUIRE(plain.ok());
  REQUIRE(with_probe.ok());
  REQUIRE(plain.means.size() == with_probe.means.size());
  for (std::size_t k = 0; k < plain.means.size(); ++k) {
    INFO(plain.means[k].first);
    CHECK(std::memcmp(&plain.means[k].second, &with_probe.means[k].second, sizeof(double)) == 0);
  }
  CHECK(plain.final_poses == with_probe.final_poses);

  std::ifstream in(dir / "trace.csv");
  std::string header;
  REQUIRE(std::getline(in, header));
  const std::vector<std::string> names = split(header);
  auto column = [&](const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    REQUIRE(it != names.end());
    return static_cast<std::size_t>(it - names.begin());
  };
  const std::size_t steps = column("adam_iterations"), distance = column("probe_distance_m"),
                    gap = column("probe_surrogate_gap");
  int rows = 0, early = 0;
  for (std::string line; std::getline(in, line);) {
    const std::vector<std::string> cells = split(line);
    const double used = std::stod(cells[steps]);
    CHECK(used >= 1);
    CHECK(used <= 100);
    if (used < 100) ++early;
    // Both plans start from the same point; the probe never returns a worse surrogate than its
    // own start, but the early plan may be better or worse than the 100-step one.
    CHECK(std::stod(cells[distance]) >= 0.0);
    CHECK(std::isfinite(std::stod(cells[gap])));
    if (used == 100) CHECK(std::stod(cells[distance]) == 0.0);
    ++rows;
  }
  CHECK(rows == 120);
  CHECK(early > 0);  // the tolerance did stop some plans
  fs::remove_all(dir);
}

TEST_CASE("the run record gives the Adam steps per plan", "[planner][probe]") {
  const TrialResult fixed = fp_aw_trial({{"planner.adam.tolerance_m", "0"}});
  REQUIRE(fixed.ok());
  const nlohmann::json f = fixed.method_summary->to_json()["adam_iterations"];
  CHECK(f["mean"].get<double>() == 100.0);
  CHECK(f["p95"].get<int>() == 100);
  CHECK(f["max"].get<int>() == 100);
  const TrialResult early = fp_aw_trial({{"planner.adam.tolerance_m", "0.002"}});
  REQUIRE(early.ok());
  const nlohmann::json e = early.method_summary->to_json()["adam_iterations"];
  CHECK(e["mean"].get<double>() < 100.0);
  CHECK(e["p95"].get<int>() <= e["max"].get<int>());
  CHECK(e["mean"].get<double>() <= e["max"].get<int>());
}
