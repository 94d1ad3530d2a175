#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "source_dir.hpp"
#include "formbench/core/atomic_file.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/experiment/experiment_config.hpp"
#include "formbench/methods/planning_parameters.hpp"
#include "formbench/methods/shape_parameters.hpp"

using namespace formbench;
namespace fs = std::filesystem;

namespace {

fs::path scratch() {
  const auto d = fs::temp_directory_path() / ("formbench-exp-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

fs::path write(const std::string& name, const std::string& text) {
  const auto p = scratch() / name;
  std::ofstream(p) << text;
  return p;
}

std::string experiment_text(const std::string& extra = "") {
  const std::string c = (kSource / "configs").string();
  return "name: t\nseed: 5\nsteps: 50\ntrials: 2\n"
         "environments: [" + (kSource / "environments/env1.yaml").string() + ", " +
         (kSource / "environments/env2.yaml").string() + "]\n"
         "methods: [" + c + "/methods/fp-aw.yaml, " + c + "/methods/fp.yaml, " + c + "/methods/fs.yaml, " + c + "/methods/af.yaml]\n"
         "true_costs: [protection, obstacle, violation]\noutput: out\n" + extra;
}

std::string error_of(const fs::path& file, const std::vector<std::string>& sets = {}) {
  try {
    load_experiment(file, sets);
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("expected an InputError");
  return {};
}
}  // namespace

TEST_CASE("the paper config loads and enumerates its unique runs", "[experiment]") {
  const Experiment e = load_experiment(kSource / "configs/paper.yaml");
  CHECK(e.environments.size() == 4);
  CHECK(e.methods.size() == 4);
  CHECK(e.trials == 5);
  const auto runs = enumerate_runs(e);
  // FP-AW runs once per true cost; FP, FS, AF once each: (3 + 1 + 1 + 1) x 4 envs x 5 trials.
  CHECK(runs.size() == 120);
  std::set<std::string> ids;
  std::set<std::uint64_t> seeds;
  for (const auto& r : runs) {
    ids.insert(r.id);
    seeds.insert(r.seed);
  }
  CHECK(ids.size() == runs.size());
  CHECK(seeds.size() == runs.size());
  CHECK(runs.front().id == "env1__FP-AW__protection__t0");
  // Seeds depend on what a run is, not on the config around it.
  const Experiment again = load_experiment(kSource / "configs/paper.yaml", {"trials=7"});
  CHECK(enumerate_runs(again).front().seed == runs.front().seed);
  CHECK(again.digest != e.digest);
}

TEST_CASE("overrides given with --set change experiment and method values", "[experiment]") {
  const auto f = write("ok.yaml", experiment_text());
  const Experiment e = load_experiment(f, {"trials=3", "methods.FP-AW.planner.adam.iterations=7",
                                           "methods.FS.box.half_length_m=0.3"});
  CHECK(e.trials == 3);
  CHECK(dynamic_cast<const PlanningParameters&>(*e.methods[0].parameters).planner.planner.adam.iterations == 7);
  CHECK(dynamic_cast<const ShapeParameters&>(*e.methods[2].parameters).box.half_length_m == 0.3);
  CHECK(e.resolved["methods"][0]["config"]["planner"]["adam"]["iterations"] == 7);
  CHECK(e.output_folder == scratch() / "out");
}

TEST_CASE("a method's list element set by index or by name changes the resolved config and digest",
          "[experiment]") {
  const auto f = write("ok.yaml", experiment_text());
  const Experiment base = load_experiment(f);
  const Experiment by_index = load_experiment(f, {"methods.FP-AW.planner.basis[2].zeta_per_m2=25"});
  const Experiment by_name = load_experiment(f, {"methods.FP-AW.planner.basis[obstacle].zeta_per_m2=25"});
  CHECK(dynamic_cast<const PlanningParameters&>(*by_index.methods[0].parameters).planner.basis[2].zeta_per_m2 == 25);
  CHECK(by_index.resolved["methods"][0]["config"]["planner"]["basis"][2]["zeta_per_m2"] == 25.0);
  CHECK(base.resolved["methods"][0]["config"]["planner"]["basis"][2]["zeta_per_m2"] == 10.0);
  CHECK(by_index.digest != base.digest);
  CHECK(by_name.digest == by_index.digest);
  // The same change written into a copy of the method file gives the same config, so the same digest.
  std::string method = read_file(kSource / "configs/methods/fp-aw.yaml");
  const std::string from = "{name: obstacle, zeta_per_m2: 10}";
  REQUIRE(method.find(from) != std::string::npos);
  method.replace(method.find(from), from.size(), "{name: obstacle, zeta_per_m2: 25}");
  const fs::path edited = write("fp-aw-edited.yaml", method);
  std::string text = experiment_text();
  const std::string original = (kSource / "configs/methods/fp-aw.yaml").string();
  text.replace(text.find(original), original.size(), edited.string());
  const Experiment in_file = load_experiment(write("edited.yaml", text));
  // Only the method file's name differs (listed by the experiment and beside the method).
  nlohmann::json a = in_file.resolved, b = by_index.resolved;
  for (nlohmann::json* j : {&a, &b}) {
    (*j)["methods"][0].erase("file");
    (*j)["experiment"]["methods"].erase(0);
  }
  CHECK(a == b);
  // A nested key inside an element, and an element of the experiment's own lists.
  const Experiment nested = load_experiment(f, {"methods.FP.planner.basis[protection].neighbours.kind=within_radius",
                                                "environments[1]=" + (kSource / "environments/env3.yaml").string()});
  CHECK(dynamic_cast<const PlanningParameters&>(*nested.methods[1].parameters).planner.basis[1].neighbours.kind == NeighbourKind::within_radius);
  CHECK(nested.environments[1].name == "env3");
}

TEST_CASE("bad experiment input names file, line and field", "[experiment][bad-input]") {
  CHECK_THAT(error_of(write("u.yaml", experiment_text("colour: red\n"))),
             Catch::Contains("u.yaml:9:1: field 'colour': unknown key"));
  const fs::path valid = write("set.yaml", experiment_text());
  CHECK_THAT(error_of(valid, {"trials=-1"}),
             Catch::Contains("--set trials: field 'trials': ") && Catch::Contains("must lie in"));
  // A bad --set on a valid file, and a part of the message it must give.
  const std::vector<std::pair<std::string, std::string>> bad_sets = {
      {"methods.NOPE.x=1", "no method named 'NOPE'"},
      {"methods.FP.planner.adam.typo=1", "--set planner.adam.typo: field 'planner.adam.typo': unknown key"},
      {"true_costs=[protection, speed]", "unknown true cost 'speed'"},
      {"environments=[nowhere.yaml]", "nowhere.yaml: file does not exist"},
      {"steps", "expected key.path=value"},
      {"methods.FP-AW.planner.basis[7].zeta_per_m2=1",
       "index 7 is out of range: 'planner.basis' has 5 element(s) (indices 0 to 4)"},
      {"methods.FP.planner.basis[obstacle].zeta_per_m2=-1", "--set planner.basis[2].zeta_per_m2: field 'planner.basis[2]"},
      {"environments[5]=x.yaml", "'environments' has 2 element(s)"},
      {"environments[1]=nowhere.yaml", "--set environments[1]: field 'environments[1]': "}};
  for (const auto& [set, expected] : bad_sets) {
    INFO("--set " << set);
    CHECK_THAT(error_of(valid, {set}), Catch::Contains(expected));
  }
}

TEST_CASE("bad method configs are rejected at load", "[experiment][bad-input]") {
  const std::string c = (kSource / "configs/methods").string();
  auto method_error = [](const std::string& text) {
    const auto f = write("method.yaml", text);
    try {
      load_method_config(f.string());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    FAIL("expected an InputError");
    return std::string();
  };
  CHECK_THAT(method_error("name: X\nkind: magic\n"), Catch::Contains("field 'kind': unknown value 'magic' (known: fp-aw, fp, fs, af)"));
  CHECK_THAT(method_error("name: X\nkind: fp\nplanner: {basis: [{name: gravity}]}\n"),
             Catch::Contains("field 'planner.basis[0].name': unknown value 'gravity' (known: "));
  CHECK_THAT(method_error("name: X\nkind: af\naffine: {graph: wheel}\n"),
             Catch::Contains("field 'affine.graph': invalid affine formation design"));
  CHECK_THAT(method_error("name: a/b\nkind: fs\n"), Catch::Contains("field 'name': must be a plain name"));
  CHECK_THAT(method_error("name: X\nkind: fp\nplanner: {basis: [{name: proximity}], adam: {learning_rate: -1}}\n"),
             Catch::Contains("planner.adam"));
  const MethodConfig ok = load_method_config(c + "/af.yaml");
  CHECK(ok.kind == "af");
  CHECK(dynamic_cast<const ShapeParameters&>(*ok.parameters).certificate.enabled);
}
