// The world's options (docs/calibration.md) through the real CLI, as scripts/calibrate.py uses
// them: FS's and AF's farthest-agent measure agrees with the trace it summarises, a waiting
// leader stands still exactly while an agent lags, the protection normalisation rescales the
// reported protection only, and `env generate` keeps threats and obstacles in their band.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_process.hpp"

using namespace formbench::cli_test;
namespace fs = std::filesystem;

namespace {

/// The trace's rows as numbers, by column name.
struct WorldTrace {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  double at(std::size_t row, const std::string& name) const {
    const auto it = std::find(columns.begin(), columns.end(), name);
    REQUIRE(it != columns.end());
    return rows[row][static_cast<std::size_t>(it - columns.begin())];
  }
};

WorldTrace read_world_trace(const fs::path& file) {
  std::istringstream in(slurp(file));
  WorldTrace t;
  std::string line, cell;
  std::getline(in, line);
  for (std::istringstream header(line); std::getline(header, cell, ',');) t.columns.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (std::istringstream cells(line); std::getline(cells, cell, ',');) row.push_back(cell.empty() ? NAN : std::stod(cell));
    t.rows.push_back(row);
  }
  return t;
}

/// The largest agent-leader distance of a trace row (4 agents).
double farthest_agent(const WorldTrace& t, std::size_t row) {
  double d = 0.0;
  for (int i = 0; i < 4; ++i) {
    const std::string a = "agent" + std::to_string(i);
    d = std::max(d, std::hypot(t.at(row, a + "_x") - t.at(row, "leader_x"), t.at(row, a + "_y") - t.at(row, "leader_y")));
  }
  return d;
}

nlohmann::json world_trial(const std::vector<std::string>& args) {
  const CliResult r = run_cli(args);
  INFO(describe(r));
  REQUIRE(r.exit_code == 0);
  return nlohmann::json::parse(r.out);
}

std::string world_env1() { return (source_dir() / "environments/env1.yaml").string(); }
std::string world_method(const std::string& file) { return (source_dir() / "configs/methods" / file).string(); }

}  // namespace

TEST_CASE("FS and AF record the mean farthest agent-leader distance of their trace", "[cli][world]") {
  const fs::path dir = scratch_dir("world-farthest");
  for (const std::string file : {"fs.yaml", "af.yaml"}) {
    const fs::path csv = dir / (file + ".csv");
    const nlohmann::json summary =
        world_trial({"trial", "--env", world_env1(), "--method", world_method(file), "--steps", "300", "--set", "box.half_length_m=0.4",
               "--trace", csv.string()})["method_summary"];
    const WorldTrace t = read_world_trace(csv);
    REQUIRE(t.rows.size() == 300);
    double sum = 0.0;
    for (std::size_t k = 0; k < t.rows.size(); ++k) sum += farthest_agent(t, k);
    INFO(file);
    // The trace prints 9 significant digits.
    CHECK(summary["mean_max_leader_distance_m"].get<double>() == Approx(sum / 300.0).epsilon(1e-7));
    CHECK(summary["mean_max_leader_distance_m"].get<double>() > 0.3);  // the 0.4 x 0.25 m box's corners are 0.47 m out
  }
}

TEST_CASE("a waiting leader stands still exactly while an agent is beyond its lag distance", "[cli][world]") {
  const fs::path dir = scratch_dir("world-wait");
  const fs::path experiment = dir / "wait.yaml";
  // FS without its certificate: a leader command of 0 leaves the leader where it is, bit for bit.
  // Its agents start 0.35 m out and close in on the 0.15 m box (corners 0.21 m out).
  std::ofstream(experiment) << "name: wait\nseed: 1\nsteps: 150\ntrials: 1\nenvironments: [" << world_env1()
                            << "]\nmethods: [" << world_method("fs.yaml") << "]\ntrue_costs: [protection]\n"
                            << "output: never-written\nleader: {lag_policy: wait, lag_distance_m: 0.33}\n";
  const std::vector<std::string> fs_alone = {"--method", world_method("fs.yaml"), "--steps", "150", "--set",
                                             "barrier_certificate.enabled=false"};
  std::vector<std::string> waiting = {"trial", "--env", world_env1(), "--experiment", experiment.string(), "--trace",
                                      (dir / "wait.csv").string()};
  std::vector<std::string> driving = {"trial", "--env", world_env1(), "--trace", (dir / "drive.csv").string()};
  waiting.insert(waiting.end(), fs_alone.begin(), fs_alone.end());
  driving.insert(driving.end(), fs_alone.begin(), fs_alone.end());
  world_trial(waiting);
  world_trial(driving);
  const WorldTrace wait = read_world_trace(dir / "wait.csv"), drive = read_world_trace(dir / "drive.csv");
  // While an agent lags the leader's command is 0, so it does not move at all; otherwise it
  // drives (a command across its heading only turns it, so not every such step moves it).
  int waited = 0, drove = 0, moved = 0;
  for (std::size_t k = 0; k + 1 < wait.rows.size(); ++k) {
    const bool still = wait.at(k + 1, "leader_x") == wait.at(k, "leader_x") && wait.at(k + 1, "leader_y") == wait.at(k, "leader_y");
    INFO("step " << k << ": farthest agent " << farthest_agent(wait, k) << " m");
    // 0.33 m +- the trace's rounding: decide only away from the boundary.
    if (farthest_agent(wait, k) > 0.3301) {
      CHECK(still);
      ++waited;
    } else if (farthest_agent(wait, k) < 0.3299) {
      ++drove;
      moved += still ? 0 : 1;
    }
  }
  CHECK(waited > 0);
  CHECK(drove > 0);
  CHECK(moved > drove / 2);
  // The default leader drives whatever the agents do: it gets further along in the same steps.
  auto travelled = [](const WorldTrace& t) {
    double d = 0.0;
    for (std::size_t k = 0; k + 1 < t.rows.size(); ++k)
      d += std::hypot(t.at(k + 1, "leader_x") - t.at(k, "leader_x"), t.at(k + 1, "leader_y") - t.at(k, "leader_y"));
    return d;
  };
  CHECK(travelled(drive) > travelled(wait) + 0.01);
}

TEST_CASE("protection_normalisation sum_over_threats multiplies the reported protection by T only", "[cli][world]") {
  const auto base = std::vector<std::string>{"trial", "--env", world_env1(), "--method", world_method("fs.yaml"), "--steps", "200"};
  const nlohmann::json mean = world_trial(base)["means"];
  const fs::path dir = scratch_dir("world-normalisation");
  const fs::path experiment = dir / "sum.yaml";
  std::ofstream(experiment) << "name: sum\nseed: 1\nsteps: 200\ntrials: 1\nenvironments: [" << world_env1()
                            << "]\nmethods: [" << world_method("fs.yaml") << "]\ntrue_costs: [protection]\n"
                            << "output: never-written\ntrue_cost_parameters: {protection_normalisation: sum_over_threats}\n";
  std::vector<std::string> with_experiment = base;
  with_experiment.insert(with_experiment.end(), {"--experiment", experiment.string()});
  const nlohmann::json sum = world_trial(with_experiment)["means"];
  CHECK(sum["protection"].get<double>() == Approx(3.0 * mean["protection"].get<double>()).epsilon(1e-12));  // env1: 3 threats
  for (const char* name : {"protection_raw", "obstacle", "violation"}) CHECK(sum[name] == mean[name]);
}

TEST_CASE("env generate keeps threats and obstacles within their largest distance of the route", "[cli][world]") {
  const fs::path dir = scratch_dir("world-generate");
  const fs::path out = dir / "near.yaml";
  const CliResult r = run_cli({"env", "generate", "--seed", "5", "--threats", "6", "--clearance", "0.05",
                               "--threat-max-distance", "0.3", "--obstacle-max-distance", "0.4", "--out", out.string()});
  INFO(describe(r));
  REQUIRE(r.exit_code == 0);
  const std::string text = slurp(out);
  CHECK(text.find("\"threat_path_max_m\":0.3") != std::string::npos);
  CHECK(text.find("\"obstacle_path_max_m\":0.4") != std::string::npos);
  const CliResult bad = run_cli({"env", "generate", "--seed", "5", "--threat-max-distance", "0.1", "--out",
                                 (dir / "bad.yaml").string()});
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("threats") != std::string::npos);
  CHECK(bad.err.find("must exceed their clearance 0.25") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "bad.yaml"));
  const fs::path far = dir / "far.yaml";
  const CliResult apart = run_cli({"env", "generate", "--seed", "5", "--obstacle-clearance", "0.5", "--out", far.string()});
  INFO(describe(apart));
  REQUIRE(apart.exit_code == 0);
  CHECK(slurp(far).find("\"obstacle_path_clearance_m\":0.5") != std::string::npos);
}
