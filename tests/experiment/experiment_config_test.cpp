#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <set>

#include "formbench/core/input_error.hpp"
#include "formbench/experiment/experiment_config.hpp"
#include "formbench/methods/planning_parameters.hpp"
#include "formbench/methods/shape_parameters.hpp"

using namespace formbench;
namespace fs = std::filesystem;

namespace {
const fs::path kSource = FORMBENCH_SOURCE_DIR;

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
  CHECK(e.output == scratch() / "out");
}

TEST_CASE("bad experiment input names file, line and field", "[experiment][bad-input]") {
  CHECK_THAT(error_of(write("u.yaml", experiment_text("colour: red\n"))),
             Catch::Contains("u.yaml:9:1: field 'colour': unknown key"));
  CHECK_THAT(error_of(write("n.yaml", experiment_text()), {"trials=-1"}),
             Catch::Contains("--set trials: field 'trials': must lie in"));
  CHECK_THAT(error_of(write("m.yaml", experiment_text()), {"methods.NOPE.x=1"}),
             Catch::Contains("no method named 'NOPE'"));
  CHECK_THAT(error_of(write("k.yaml", experiment_text()), {"methods.FP.planner.adam.typo=1"}),
             Catch::Contains("--set planner.adam.typo: field 'planner.adam.typo': unknown key"));
  CHECK_THAT(error_of(write("c.yaml", experiment_text()), {"true_costs=[protection, speed]"}),
             Catch::Contains("unknown true cost 'speed'"));
  CHECK_THAT(error_of(write("e.yaml", experiment_text()), {"environments=[nowhere.yaml]"}),
             Catch::Contains("nowhere.yaml: file does not exist"));
  CHECK_THAT(error_of(write("s.yaml", experiment_text()), {"steps"}),
             Catch::Contains("expected key.path=value"));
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
