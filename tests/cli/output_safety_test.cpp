// Output safety: names that become file names (scene, method and experiment `name:`) cannot
// hold '/' or '..', and nothing a run, tables or merge writes lands outside the output folder,
// even from a tampered manifest.
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "cli_process.hpp"
#include "formbench/core/checksum.hpp"

using namespace formbench::cli_test;
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kUnsafeNames = {"../escape", "a/b", "..", ".", "/abs", "a\\\\b",
                                               "tab\\there", ""};

/// `text` with its `name:` line replaced (the name double-quoted, YAML escapes allowed).
std::string with_name(const std::string& text, const std::string& name) {
  std::size_t begin = text.rfind("name: ", 0) == 0 ? 0 : text.find("\nname: ");
  REQUIRE(begin != std::string::npos);
  if (begin != 0) ++begin;
  const auto end = text.find('\n', begin);
  return text.substr(0, begin) + "name: \"" + name + "\"" + text.substr(end);
}

void check_name_rejected(const CliResult& r) {
  INFO(describe(r));
  CHECK(r.signal == 0);
  CHECK(r.exit_code == 2);
  CHECK(r.err.rfind("formbench: error: ", 0) == 0);
  CHECK(r.err.find("field 'name'") != std::string::npos);
}

std::set<std::string> all_files(const fs::path& root) {
  std::set<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root)) files.insert(fs::relative(e.path(), root).string());
  return files;
}

/// A small finished run in `root`/out (FS and AF in env1, 20 steps).
fs::path small_run(const fs::path& root) {
  const fs::path out = root / "out";
  const CliResult r = run_cli({"run", (source_dir() / "tests/bad_inputs/experiment/valid_base.yaml").string(),
                               "-q", "-j", "1", "--set", "trials=2", "--set", "output=" + out.string()});
  INFO(describe(r));
  REQUIRE(r.exit_code == 0);
  return out;
}

/// Replace the first run id of `folder`'s manifest by "../../evil" and put a copy of that run's
/// record where the escaped id points (root/evil.json), so a reader following it would find one.
/// The manifest gets the checksum of its new content: a deliberate edit, which the checksum (made
/// to catch accidents) does not stop, so the id check behind it is what is tested.
void tamper_first_run_id(const fs::path& folder, const fs::path& root) {
  auto manifest = nlohmann::json::parse(slurp(folder / "manifest.json"));
  const std::string victim = manifest["runs"][0]["id"];
  manifest["runs"][0]["id"] = "../../evil";
  std::ofstream(folder / "manifest.json", std::ios::trunc) << formbench::with_checksum(manifest).dump(1);
  fs::copy_file(folder / "runs" / (victim + ".json"), root / "evil.json");
}

}  // namespace

TEST_CASE("scene and method and experiment names with '/' or '..' are rejected", "[cli][output-safety]") {
  const fs::path dir = scratch_dir("unsafe-names");
  const std::string scene = slurp(source_dir() / "environments/env1.yaml");
  const std::string method = slurp(source_dir() / "configs/methods/fs.yaml");
  const std::string experiment = slurp(source_dir() / "tests/bad_inputs/experiment/valid_base.yaml");
  REQUIRE(!scene.empty());
  for (const auto& name : kUnsafeNames) {
    INFO("name: \"" << name << "\"");
    std::ofstream(dir / "scene.yaml", std::ios::trunc) << with_name(scene, name);
    check_name_rejected(run_cli({"env", "validate", (dir / "scene.yaml").string()}));
    std::ofstream(dir / "method.yaml", std::ios::trunc) << with_name(method, name);
    check_name_rejected(run_cli({"trial", "--env", (source_dir() / "environments/env1.yaml").string(),
                                 "--method", (dir / "method.yaml").string(), "--steps", "2"}));
    // The experiment names the two above by absolute path; its own name is checked too.
    std::ofstream(dir / "experiment.yaml", std::ios::trunc) << with_name(experiment, name);
    check_name_rejected(run_cli({"run", (dir / "experiment.yaml").string(), "--set",
                                 "output=" + (dir / "out").string()}));
  }
  // Through --set too: the override is checked like the file.
  const std::string config = (source_dir() / "tests/bad_inputs/experiment/valid_base.yaml").string();
  for (const char* set : {"name=../up", "methods.FS.name=../up", "methods.AF.name=a/b"})
    check_name_rejected(run_cli({"run", config, "--set", set, "--set", "output=" + (dir / "out").string()}));
  // And `env generate --name`: nothing is written.
  const CliResult gen = run_cli({"env", "generate", "--seed", "3", "--name", "../up", "--out",
                                 (dir / "generated.yaml").string()});
  INFO(describe(gen));
  CHECK(gen.exit_code == 2);
  CHECK(gen.err.find("field '--name'") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "generated.yaml"));
  CHECK_FALSE(fs::exists(dir / "out"));
  CHECK(all_files(dir) == std::set<std::string>{"scene.yaml", "method.yaml", "experiment.yaml"});
}

TEST_CASE("a run writes only inside its output folder with one file per run id", "[cli][output-safety]") {
  const fs::path root = scratch_dir("ids-inside");
  const fs::path out = small_run(root);
  const auto manifest = nlohmann::json::parse(slurp(out / "manifest.json"));
  std::set<std::string> expected = {"out"};
  for (const char* f : {"manifest.json", "runs", "timing", "tables.csv", "tables.json", "tables.md", "runs.csv"})
    expected.insert(std::string("out/") + f);
  for (const auto& r : manifest.at("runs")) {
    const std::string id = r.at("id");
    INFO(id);
    CHECK(id.find('/') == std::string::npos);
    CHECK(id.find("..") == std::string::npos);
    expected.insert("out/runs/" + id + ".json");
    expected.insert("out/timing/" + id + ".json");
  }
  CHECK(manifest.at("runs").size() == 4);
  CHECK(all_files(root) == expected);
}

TEST_CASE("a tampered manifest's run id cannot make tables or run write outside", "[cli][output-safety]") {
  const fs::path root = scratch_dir("tampered");
  const fs::path out = small_run(root);
  tamper_first_run_id(out, root);
  const auto before = all_files(root);

  const CliResult tables = run_cli({"tables", out.string()});
  INFO(describe(tables));
  CHECK(tables.exit_code == 2);
  CHECK(tables.err.find("unsafe run id '../../evil'") != std::string::npos);
  CHECK(all_files(root) == before);
  // `run` rebuilds the manifest from the config: the tampered id is simply gone.
  const CliResult rerun = run_cli({"run", (source_dir() / "tests/bad_inputs/experiment/valid_base.yaml").string(),
                                   "-q", "-j", "1", "--set", "trials=2", "--set", "output=" + out.string()});
  INFO(describe(rerun));
  CHECK(rerun.exit_code == 0);
  CHECK(all_files(root) == before);
}

TEST_CASE("merge refuses a tampered run id before writing anything outside its output",
          "[cli][output-safety]") {
  // Run ids from a shard manifest become paths: "../../evil" would copy
  // <shard>/runs/../../evil.json to <out>/runs/../../evil.json, outside <out>. read_manifest
  // refuses the id before any path is built.
  const fs::path root = scratch_dir("tampered-merge");
  const fs::path shard = small_run(root);
  tamper_first_run_id(shard, root);
  fs::create_directories(root / "deep");
  const CliResult merge = run_cli({"merge", shard.string(), "--out", (root / "deep/merged").string()});
  INFO(describe(merge));
  CHECK(merge.exit_code == 2);
  CHECK(merge.err.find("unsafe run id") != std::string::npos);
  CHECK_FALSE(fs::exists(root / "deep/evil.json"));
}

TEST_CASE("names whose run id would be too long for a file name are input errors",
          "[cli][output-safety]") {
  // Each name may have 200 characters, but the run id <env>__<method>__<cost>__t<k>.json of two
  // such names would exceed NAME_MAX (255): refused at load, before the output folder exists.
  const fs::path dir = scratch_dir("long-names");
  const std::string long_name(150, 'n');
  std::ofstream(dir / "scene.yaml") << with_name(slurp(source_dir() / "environments/env1.yaml"), long_name);
  std::ofstream(dir / "method.yaml") << with_name(slurp(source_dir() / "configs/methods/fs.yaml"), "M" + long_name);
  std::ofstream(dir / "experiment.yaml") << "name: long\nseed: 1\nsteps: 5\ntrials: 1\n"
                                            "environments: [scene.yaml]\nmethods: [method.yaml]\n"
                                            "true_costs: [protection]\noutput: out\n";
  const CliResult r = run_cli({"run", (dir / "experiment.yaml").string(), "-q"});
  INFO(describe(r));
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("field '") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "out"));
}
