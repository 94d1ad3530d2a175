// The stored records (run_record.hpp, manifest.hpp, experiment_config.hpp): each one field list
// writes a file and reads it back, read(write(x)) == x; a file of a newer major schema is refused
// naming it; a run whose method throws is one failed record while the batch finishes.
#include <catch2/catch.hpp>

#include <filesystem>
#include <memory>
#include <stdexcept>

#include "formbench/core/atomic_file.hpp"
#include "formbench/core/checksum.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/experiment/manifest.hpp"
#include "formbench/experiment/output_folder.hpp"
#include "formbench/experiment/replay.hpp"
#include "formbench/experiment/trial_runner.hpp"
#include "formbench/methods/method_registry.hpp"
#include "scratch_folder.hpp"
#include "source_dir.hpp"

using namespace formbench;
namespace fs = std::filesystem;

namespace {

fs::path records_scratch(const std::string& name) { return scratch_folder("records", name); }

Experiment records_experiment(const std::vector<std::string>& extra = {}) {
  std::vector<std::string> sets = {"steps=40", "trials=1"};
  sets.insert(sets.end(), extra.begin(), extra.end());
  return load_experiment(kSource / "configs/smoke.yaml", sets);
}

/// Every stored field of two records, the method summary as stored.
void require_same_record(const RunRecord& a, const RunRecord& b) {
  CHECK(a.id == b.id);
  CHECK(a.environment == b.environment);
  CHECK(a.method == b.method);
  CHECK(a.true_cost == b.true_cost);
  CHECK(a.trial == b.trial);
  CHECK(a.seed == b.seed);
  CHECK(a.config_digest == b.config_digest);
  CHECK(a.status == b.status);
  CHECK(a.reason == b.reason);
  CHECK(a.steps == b.steps);
  CHECK(a.means == b.means);
  CHECK(a.obstacle_crossings == b.obstacle_crossings);
  CHECK(a.safety == b.safety);
  CHECK(a.leader == b.leader);
  CHECK(a.final_poses == b.final_poses);
  CHECK((a.method_summary == nullptr) == (b.method_summary == nullptr));
  if (a.method_summary && b.method_summary) CHECK(a.method_summary->to_json() == b.method_summary->to_json());
}

// A method kind whose every step throws: the failure a trial must turn into a failed record.
struct ThrowingParameters : MethodParameters {
  template <class Archive>
  void serialize(Archive&) {}
};
class ThrowingMethod final : public FormationMethod {
 public:
  explicit ThrowingMethod(int agents) : desired_(2, agents) {}
  void step(const MethodStepInput& in, Eigen::Matrix2Xd&) override {
    throw std::runtime_error("the throwing kind fails at step " + std::to_string(in.step));
  }
  const Eigen::Matrix2Xd& desired() const override { return desired_; }
  std::unique_ptr<MethodSummary> summary() const override { return nullptr; }

 private:
  Eigen::Matrix2Xd desired_;
};
void register_throwing_kind() {
  if (find_method_kind("records-test-throwing")) return;
  register_method_kind({"records-test-throwing", "test only: throws at its first step", false,
                        [](YamlReader& r) -> std::shared_ptr<MethodParameters> {
                          return read_method_parameters<ThrowingParameters>(r);
                        },
                        [](const MethodParameters&, const MethodContext& c) -> std::unique_ptr<FormationMethod> {
                          return std::make_unique<ThrowingMethod>(c.scene.num_agents());
                        },
                        &write_method_parameters<ThrowingParameters>});
}

}  // namespace

TEST_CASE("a run record reads back as the record written, ok or failed", "[records]") {
  const Experiment e = records_experiment();
  const std::vector<RunSpec> runs = enumerate_runs(e);
  REQUIRE(runs.size() >= 4);
  for (const RunSpec& spec : {runs.front(), runs.back()}) {
    RunRecord made = run_one(e, spec);
    made.config_digest = e.digest;
    REQUIRE(made.ok());
    REQUIRE(made.method_summary);
    const nlohmann::json written = to_json(made);
    const RunRecord read = run_record_from_json(written, "record.json");
    require_same_record(made, read);
    // Written again, the bytes are the same: a cached record is the record the run would write.
    CHECK(to_json(read).dump() == written.dump());
    CHECK(written.at("schema") == "formbench.run/1");
  }
  RunRecord failed = make_run_record(runs[1], failed_trial(40, "non-finite velocity command at step 3"));
  const nlohmann::json written = to_json(failed);
  CHECK_FALSE(written.contains("means"));  // a failed run stores what it is and why, no numbers
  const RunRecord read = run_record_from_json(written, "failed.json");
  require_same_record(failed, read);
  CHECK(read.reason == "non-finite velocity command at step 3");
}

TEST_CASE("a run record with a missing or wrong field is refused naming the file and field", "[records]") {
  const Experiment e = records_experiment();
  nlohmann::json written = to_json(run_one(e, enumerate_runs(e).front()));
  nlohmann::json no_status = written;
  no_status.erase("status");
  CHECK_THROWS_WITH(run_record_from_json(no_status, "dir/runs/x.json"),
                    Catch::Contains("dir/runs/x.json") && Catch::Contains("'status'") && Catch::Contains("missing"));
  nlohmann::json bad_mean = written;
  bad_mean["means"]["protection"] = "low";
  CHECK_THROWS_WITH(run_record_from_json(bad_mean, "x.json"), Catch::Contains("'means'"));
  nlohmann::json bad_status = written;
  bad_status["status"] = "maybe";
  CHECK_THROWS_WITH(run_record_from_json(bad_status, "x.json"), Catch::Contains("unknown value 'maybe'"));
}

TEST_CASE("a timing record and a manifest read back as written", "[records]") {
  const RunTiming timing{"env1__FS__all__t0", 1.25};
  const RunTiming read = run_timing_from_json(to_json(timing), "timing.json");
  CHECK(read.id == timing.id);
  CHECK(read.wall_s == timing.wall_s);

  const Experiment e = records_experiment();
  const fs::path folder = records_scratch("manifest");
  Manifest m = make_manifest(e, enumerate_runs(e), ShardSelection{1, 3}, folder);
  m.merged_from = {"../a", "../b"};
  const nlohmann::json written = to_json(m);
  CHECK(written.at("schema") == "formbench.manifest/1.1");
  const Manifest back = manifest_from_json(written, "manifest.json");
  CHECK(to_json(back) == written);
  CHECK(back.runs.size() == m.runs.size());
  CHECK(back.runs.back().seed == m.runs.back().seed);
  CHECK(back.shard.index == 1);
  CHECK(back.steps() == 40);
  // The experiment file by its path from the folder, not from where the command ran.
  CHECK(back.source_file == fs::path(relative_to_folder(kSource / "configs/smoke.yaml", folder)).string());
  CHECK(fs::path(back.source_file).is_relative());
}

TEST_CASE("files of a newer major schema are refused naming the file, older minors are read", "[records]") {
  const Experiment e = records_experiment();
  nlohmann::json record = to_json(run_one(e, enumerate_runs(e).front()));
  record["schema"] = "formbench.run/2";
  CHECK_THROWS_WITH(run_record_from_json(record, "out/runs/a.json"),
                    Catch::Contains("out/runs/a.json") && Catch::Contains("'schema'") &&
                        Catch::Contains("formbench.run/2 is newer than this formbench reads"));
  record["schema"] = "formbench.run/1.7";  // a newer minor: what it added is ignored
  record["added_by_a_newer_minor"] = 1;
  CHECK(run_record_from_json(record, "a.json").ok());
  record["schema"] = "formbench.manifest/1";
  CHECK_THROWS_WITH(run_record_from_json(record, "a.json"), Catch::Contains("not the schema of this file"));
  record.erase("schema");  // failed records of formbench before this one had none
  CHECK(run_record_from_json(record, "a.json").ok());

  nlohmann::json manifest = to_json(make_manifest(e, enumerate_runs(e), {}, records_scratch("newer")));
  manifest["schema"] = "formbench.manifest/1";  // the committed folders' version
  CHECK(manifest_from_json(manifest, "m.json").runs.size() == enumerate_runs(e).size());
  manifest["schema"] = "formbench.manifest/3.0";
  CHECK_THROWS_WITH(manifest_from_json(manifest, "res/manifest.json"),
                    Catch::Contains("res/manifest.json") && Catch::Contains("newer than this formbench reads"));
}

TEST_CASE("a folder holding a newer formbench's record or manifest is refused, not overwritten", "[records]") {
  const Experiment e = records_experiment();
  const fs::path out = records_scratch("folder-newer");
  RunExperimentOptions o;
  o.output = out;
  REQUIRE(run_experiment(e, make_run_function(e), o).complete);
  const fs::path record = out / "runs" / (enumerate_runs(e).front().id + ".json");
  nlohmann::json newer = nlohmann::json::parse(read_file(record));
  newer["schema"] = "formbench.run/2";
  write_file_atomically(record, with_checksum(newer).dump(1) + "\n");
  CHECK_THROWS_WITH(read_folder_runs(out), Catch::Contains(record.string()) && Catch::Contains("newer"));
  CHECK_THROWS_AS(run_experiment(e, make_run_function(e), o), InputError);
  CHECK(read_file(record) == with_checksum(newer).dump(1) + "\n");  // left as it was
  nlohmann::json manifest = nlohmann::json::parse(read_file(out / "manifest.json"));
  manifest["schema"] = "formbench.manifest/2";
  write_file_atomically(out / "manifest.json", with_checksum(manifest).dump(1) + "\n");
  CHECK_THROWS_WITH(read_manifest(out), Catch::Contains((out / "manifest.json").string()) && Catch::Contains("newer"));
}

TEST_CASE("the resolved config is written from the structs and reads back as the same config", "[records]") {
  const Experiment e = records_experiment({"methods.FP-AW.adaptive_weights.weights_solver=ipopt"});
  const nlohmann::json& config = e.resolved;
  // Defaults that applied are written, given or not.
  CHECK(config["experiment"]["true_cost_parameters"]["protection_normalisation"] == "mean_over_threats");
  CHECK(config["experiment"]["true_cost_parameters"]["obstacle_radius_m"] == 0.5);
  CHECK(config["experiment"]["leader"]["lag_policy"] == "drive");
  CHECK(config["experiment"]["leader"]["lag_distance_m"] == 1.0);
  CHECK(config["experiment"]["study_plan"] == "");
  const nlohmann::json& fp_aw = config["methods"][0]["config"];
  CHECK(fp_aw["adaptive_weights"]["validation"].is_string());
  CHECK(fp_aw["adaptive_weights"]["ipopt"]["tol"] == 1e-14);
  CHECK(fp_aw["adaptive_weights"]["ipopt"]["max_iter"] == 200);
  CHECK(fp_aw["adaptive_weights"]["initial_weights"] == "uniform");
  CHECK(config["methods"][1]["config"]["static_weights"]["weights"] == "uniform_simplex");
  CHECK(config["methods"][2]["config"]["shape"]["kind"] == "box");
  CHECK(config["methods"][3]["config"]["shape"]["kind"] == "box");
  CHECK(config["methods"][3]["config"]["affine"]["graph"].is_string());
  CHECK_FALSE(config["methods"][2]["config"].contains("affine"));
  CHECK_FALSE(config["methods"][3]["config"].contains("controller"));
  // read(write(x)) == x: the manifest's config parsed again writes the same config, with the same
  // digest, and the experiment it gives has the same settings.
  const fs::path folder = records_scratch("resolved");
  const Manifest m = make_manifest(e, enumerate_runs(e), {}, folder);
  const Experiment back = experiment_from_manifest(manifest_from_json(to_json(m), "m.json"), "m.json");
  CHECK(resolved_config(back).dump() == config.dump());
  CHECK(config_digest_of(resolved_config(back)) == e.digest);
  CHECK(back.steps == e.steps);
  CHECK(back.seed == e.seed);
  CHECK(back.true_costs == e.true_costs);
  CHECK(back.methods.size() == e.methods.size());
  for (std::size_t i = 0; i < e.methods.size(); ++i) CHECK(to_json(back.methods[i]) == to_json(e.methods[i]));
}

TEST_CASE("the config digest is of the content, not of where the files are", "[records]") {
  const Experiment e = records_experiment();
  // The same files named by absolute paths (as scripts/study passes them): the same digest.
  const Experiment absolute = records_experiment(
      {"environments=[" + (kSource / "environments/env1.yaml").string() + "]",
       "methods=[" + (kSource / "configs/methods/fp-aw.yaml").string() + ", " +
           (kSource / "configs/methods/fp.yaml").string() + ", " + (kSource / "configs/methods/fs.yaml").string() +
           ", " + (kSource / "configs/methods/af.yaml").string() + "]",
       "output=/elsewhere/out"});
  CHECK(absolute.resolved != e.resolved);  // the paths as given are kept
  CHECK(absolute.digest == e.digest);
  CHECK(records_experiment({"steps=41"}).digest != e.digest);
}

TEST_CASE("a method that throws is one failed record with its reason while the other runs finish", "[records][faults]") {
  register_throwing_kind();
  const fs::path dir = records_scratch("throwing");
  write_file_atomically(dir / "throwing.yaml", "name: Throwing\nkind: records-test-throwing\n");
  write_file_atomically(dir / "exp.yaml", "name: throwing\nseed: 1\nsteps: 30\ntrials: 2\n"
                                          "environments: [" + (kSource / "environments/env1.yaml").string() + "]\n"
                                          "methods: [throwing.yaml, " + (kSource / "configs/methods/fs.yaml").string() + "]\n"
                                          "true_costs: [protection]\noutput: out\n");
  const Experiment e = load_experiment(dir / "exp.yaml");
  RunExperimentOptions o;
  o.jobs = 2;
  const RunExperimentResult r = run_experiment(e, make_run_function(e), o);
  CHECK(r.complete);
  CHECK(r.batch.ran == 4);
  CHECK(r.batch.failed == 2);
  CHECK(r.failed_runs == 2);
  const FolderRuns runs = read_folder_runs(dir / "out");
  REQUIRE(runs.runs.size() == 4);
  for (const RunRecord& run : runs.runs) {
    INFO(run.id);
    if (run.method == "Throwing") {
      CHECK(run.status == RunStatus::kFailed);
      CHECK(run.reason == "the throwing kind fails at step 0");
      CHECK(run.steps == 30);
      CHECK(run.means.empty());
    } else {
      CHECK(run.ok());
      CHECK(run.mean("protection"));
    }
  }
  // The tables count the failures and still score the other method.
  REQUIRE(r.tables);
  const TableCell* failed = r.tables->find("protection", "env1", "Throwing");
  REQUIRE(failed);
  CHECK(failed->failed == 2);
  CHECK_FALSE(failed->mean);
  CHECK(r.tables->find("protection", "env1", "FS")->trials == 2);
}

TEST_CASE("every shipped method file reads back from its resolved config as the same config", "[records]") {
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(kSource / "configs/methods")) {
    if (entry.path().extension() != ".yaml") continue;
    INFO(entry.path().string());
    const MethodConfig m = load_method_config(entry.path().string());
    const nlohmann::json written = to_json(m);
    const MethodConfig back = parse_method_config(YAML::Load(written.dump()), "resolved");
    CHECK(to_json(back) == written);
    CHECK(back.kind == m.kind);
    CHECK(back.name == m.name);
    ++files;
  }
  CHECK(files >= 12);
}
