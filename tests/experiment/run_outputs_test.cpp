// End-to-end behaviour of the experiment runner on a small config: determinism across --jobs,
// resume, sharding + merge, and the refusal to mix configs in one folder.
#include <catch2/catch.hpp>
#include <algorithm>
#include <atomic>
#include <sstream>
#include <filesystem>

#include "scratch_folder.hpp"
#include "source_dir.hpp"
#include "formbench/core/atomic_file.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/experiment/output_folder.hpp"
#include "formbench/experiment/run_cache.hpp"
#include "formbench/experiment/trial_runner.hpp"

using namespace formbench;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) { return scratch_folder("out", name, false); }

Experiment small_experiment(const std::vector<std::string>& extra = {}) {
  std::vector<std::string> sets = {"steps=60", "trials=2"};
  sets.insert(sets.end(), extra.begin(), extra.end());
  return load_experiment(kSource / "configs/smoke.yaml", sets);
}

RunExperimentResult run_into(const Experiment& e, const fs::path& out, int jobs, ShardSelection shard = {}) {
  RunExperimentOptions o;
  o.jobs = jobs;
  o.output = out;
  o.shard = shard;
  return run_experiment(e, make_run_function(e), o);
}

/// Every file under runs/ (and the tables) must be byte-identical.
void require_same_results(const fs::path& a, const fs::path& b) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(a / "runs")) {
    const auto name = entry.path().filename();
    INFO(name.string());
    REQUIRE(fs::exists(b / "runs" / name));
    CHECK(read_file(entry.path()) == read_file(b / "runs" / name));
    ++files;
  }
  CHECK(files > 0);
  for (const char* t : {"tables.csv", "tables.json", "tables.md"}) CHECK(read_file(a / t) == read_file(b / t));
  // runs.csv too, but for its last column, wall_s (the one thing that differs between two runs).
  auto without_wall_time = [](const std::string& csv) {
    std::istringstream in(csv);
    std::string out;
    for (std::string line; std::getline(in, line);) out += line.substr(0, line.rfind(',')) + "\n";
    return out;
  };
  REQUIRE(fs::is_regular_file(a / "runs.csv"));
  CHECK(read_file(a / "runs.csv").rfind("id,environment,method,true_cost,trial,seed,status,reason,", 0) == 0);
  CHECK(without_wall_time(read_file(a / "runs.csv")) == without_wall_time(read_file(b / "runs.csv")));
}
}  // namespace

TEST_CASE("results are byte-identical with --jobs 1 and --jobs 2", "[experiment][determinism]") {
  const Experiment e = small_experiment();
  const auto a = fresh_dir("jobs1"), b = fresh_dir("jobs2");
  const auto ra = run_into(e, a, 1);
  const auto rb = run_into(e, b, 2);
  CHECK(ra.complete);
  CHECK(rb.complete);
  CHECK(ra.batch.ran == static_cast<int>(enumerate_runs(e).size()));
  CHECK(ra.failed_runs == 0);
  require_same_results(a, b);
}

TEST_CASE("a rerun resumes: finished runs are skipped, missing ones redone", "[experiment][resume]") {
  const Experiment e = small_experiment();
  const auto dir = fresh_dir("resume"), ref = fresh_dir("resume-ref");
  run_into(e, ref, 2);
  run_into(e, dir, 2);
  const auto again = run_into(e, dir, 2);
  CHECK(again.batch.ran == 0);
  CHECK(again.batch.skipped == again.batch.total);
  // Delete two run records and corrupt a third: exactly those three are redone.
  std::vector<fs::path> records;
  for (const auto& entry : fs::directory_iterator(dir / "runs")) records.push_back(entry.path());
  std::sort(records.begin(), records.end());
  fs::remove(records[0]);
  fs::remove(records[1]);
  write_file_atomically(records[2], "{\"id\": \"trunc");
  const auto resumed = run_into(e, dir, 1);
  CHECK(resumed.batch.ran == 3);
  require_same_results(dir, ref);
  // Records that parse but cannot be trusted: a digest of the wrong type, not an object, a
  // record under another run's name. Each is redone, none stops the run.
  write_file_atomically(records[0], "{\"config_digest\": 5}");
  write_file_atomically(records[1], "[1, 2]");
  write_file_atomically(records[2], read_file(records[3]));
  const auto again_resumed = run_into(e, dir, 2);
  CHECK(again_resumed.batch.ran == 3);
  require_same_results(dir, ref);
}

TEST_CASE("a folder holding another config is refused", "[experiment][resume]") {
  const auto dir = fresh_dir("mixed");
  run_into(small_experiment(), dir, 2);
  const Experiment other = small_experiment({"seed=8"});
  CHECK_THROWS_AS(run_into(other, dir, 1), InputError);
  RunExperimentOptions o;
  o.output = dir;
  o.force = true;
  const auto forced = run_experiment(other, make_run_function(other), o);
  CHECK(forced.complete);
  CHECK(forced.batch.skipped == 0);
}

TEST_CASE("merging the shards equals the unsharded run byte for byte", "[experiment][shard]") {
  const Experiment e = small_experiment();
  const auto whole = fresh_dir("whole");
  run_into(e, whole, 2);
  std::vector<fs::path> shards;
  int total = 0;
  for (int k = 0; k < 3; ++k) {
    shards.push_back(fresh_dir("shard" + std::to_string(k)));
    const auto r = run_into(e, shards.back(), 1, {k, 3});
    CHECK_FALSE(r.complete);
    CHECK_FALSE(fs::exists(shards.back() / "tables.csv"));
    total += r.batch.ran;
  }
  CHECK(total == static_cast<int>(enumerate_runs(e).size()));
  const auto merged = fresh_dir("merged");
  CHECK_THROWS_AS(merge_folders({shards[0], shards[1]}, merged), InputError);  // a run is missing
  merge_folders(shards, merged);
  require_same_results(merged, whole);
  // Shards of another config do not merge.
  const auto foreign = fresh_dir("foreign");
  run_into(small_experiment({"seed=9"}), foreign, 1, {0, 3});
  CHECK_THROWS_AS(merge_folders({shards[0], foreign}, fresh_dir("bad-merge")), InputError);
}

TEST_CASE("the run cache gives byte-identical records and reruns only the runs whose inputs changed",
          "[experiment][cache]") {
  const fs::path cache = fresh_dir("cache");
  const Experiment e = small_experiment();
  std::atomic<int> simulated{0};
  auto counting = [&](const Experiment& exp) {
    return cached_run_function(exp, [&exp, &simulated](const RunSpec& s) {
      ++simulated;
      return run_one(exp, s);
    }, cache);
  };
  auto run_cached = [&](const Experiment& exp, const fs::path& out) {
    RunExperimentOptions o;
    o.jobs = 2;
    o.output = out;
    return run_experiment(exp, counting(exp), o);
  };
  const fs::path plain = fresh_dir("cache-plain"), first = fresh_dir("cache-first"),
                 second = fresh_dir("cache-second");
  run_into(e, plain, 1);
  const int runs = static_cast<int>(enumerate_runs(e).size());
  run_cached(e, first);
  CHECK(simulated == runs);
  require_same_results(plain, first);  // storing changes nothing
  run_cached(e, second);
  CHECK(simulated == runs);  // all read back
  require_same_results(plain, second);

  // A changed FS box: only FS's runs are simulated again; the others are read back with this
  // experiment's digest.
  const Experiment changed = small_experiment({"methods.FS.box.half_length_m=0.3"});
  const fs::path third = fresh_dir("cache-third");
  simulated = 0;
  run_cached(changed, third);
  int fs_runs = 0;
  for (const RunSpec& s : enumerate_runs(changed)) fs_runs += s.method_name == "FS";
  CHECK(fs_runs > 0);
  CHECK(simulated == fs_runs);
  const fs::path fresh = fresh_dir("cache-fresh");
  run_into(changed, fresh, 1);
  require_same_results(fresh, third);
  // The digest covers the seed, the steps and the observed cost.
  const std::vector<RunSpec> specs = enumerate_runs(e);
  CHECK(run_input_digest(e, specs[0]) != run_input_digest(e, specs[1]));
  // Two runs that differ only in the observed true cost (FP-AW's protection and obstacle runs).
  const auto same_but_cost = std::find_if(specs.begin() + 1, specs.end(), [&](const RunSpec& s) {
    return s.method == specs[0].method && s.environment == specs[0].environment &&
           s.trial == specs[0].trial && s.true_cost != specs[0].true_cost;
  });
  REQUIRE(same_but_cost != specs.end());
  RunSpec relabelled = *same_but_cost;
  relabelled.seed = specs[0].seed;  // the seed alone must not be what tells them apart
  CHECK(run_input_digest(e, specs[0]) != run_input_digest(e, relabelled));
  CHECK(run_input_digest(e, specs[0]) != run_input_digest(small_experiment({"steps=61"}), specs[0]));
}
