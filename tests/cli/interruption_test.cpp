// Interruption: `formbench run` killed with SIGKILL at many moments (before it starts, while it
// writes the manifest, while runs are written, after the last run while the tables are written),
// or stopped with SIGINT, must resume with the same command to byte-identical results. Leftover
// temp files and truncated records from a crash must never be trusted.
#include <signal.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_process.hpp"

using namespace formbench::cli_test;
namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

// smoke.yaml scaled up: 6 x 8 = 48 runs of 600 steps, about 1 s at --jobs 1 (RelWithDebInfo),
// so a kill can land between, or in the middle of, many separate record writes.
constexpr int kInterruptedRuns = 48;

std::vector<std::string> run_command(const fs::path& out, int jobs) {
  // --out, not --set output=: the output path is then not part of the config digest, so
  // records in different folders are byte-comparable and a copied folder resumes.
  return {"run", (source_dir() / "configs/smoke.yaml").string(), "--jobs", std::to_string(jobs), "-q",
          "--set", "trials=8", "--set", "steps=600", "--out", out.string()};
}

CliResult complete_run(const fs::path& out, int jobs) {
  CliResult r = run_cli(run_command(out, jobs));
  INFO(describe(r));
  REQUIRE(r.exit_code == 0);
  return r;
}

/// The results of two folders are the same: tables and every run record, byte for byte.
void require_same_as_uninterrupted(const fs::path& a, const fs::path& reference) {
  for (const char* t : {"tables.csv", "tables.json", "tables.md"}) {
    INFO(t);
    REQUIRE(fs::is_regular_file(a / t));
    CHECK(slurp(a / t) == slurp(reference / t));
  }
  int n = 0;
  for (const auto& e : fs::directory_iterator(reference / "runs")) {
    INFO(e.path().filename().string());
    CHECK(slurp(a / "runs" / e.path().filename()) == slurp(e.path()));
    ++n;
  }
  CHECK(n == kInterruptedRuns);
  CHECK(finished_records(a) == kInterruptedRuns);
}

/// When to kill: a delay after the start, or the moment a condition on the folder holds.
struct KillPoint {
  std::string what;
  std::chrono::milliseconds delay{0};
  int min_records = -1;      ///< kill once at least this many records exist (-1: use delay)
  bool after_manifest = false;
  int jobs = 1;
};

bool wait_for(const KillPoint& k, CliProcess& p, const fs::path& out) {
  const auto start = std::chrono::steady_clock::now();
  while (p.running()) {
    if (k.after_manifest) {
      if (fs::exists(out / "manifest.json")) return true;
    } else if (k.min_records >= 0) {
      if (finished_records(out) >= k.min_records) return true;
    } else if (std::chrono::steady_clock::now() - start >= k.delay) {
      return true;
    }
    std::this_thread::sleep_for(200us);
  }
  return false;  // it finished before the kill point
}

}  // namespace

TEST_CASE("SIGKILL at any moment then a rerun gives the uninterrupted results", "[cli][interrupt]") {
  const fs::path root = scratch_dir("sigkill");
  const fs::path ref = root / "reference", out = root / "killed";
  complete_run(ref, 2);

  const std::vector<KillPoint> points = {
      {"at once (before main)", 0ms},
      {"after 15 ms (starting up)", 15ms},
      {"after 40 ms (loading the config, writing the manifest)", 40ms},
      {"as soon as manifest.json exists", 0ms, -1, true},
      {"after the first record", 0ms, 1},
      {"after a third of the records, 2 jobs", 0ms, kInterruptedRuns / 3, false, 2},
      {"after two thirds of the records", 0ms, 2 * kInterruptedRuns / 3},
      {"after the last record (writing the tables)", 0ms, kInterruptedRuns, false, 2},
  };
  int killed = 0, tmp_left = 0;
  for (const auto& k : points) {
    INFO("kill point: " << k.what);
    CliProcess p(run_command(out, k.jobs), root / "captures");
    wait_for(k, p, out);
    p.send(SIGKILL);
    const CliResult r = p.wait();
    INFO(describe(r));
    if (r.signal == SIGKILL) {
      ++killed;
    } else {
      CHECK(r.exit_code == 0);  // it finished just before the kill
    }
    (void)check_records_ok(out);
    if (finished_records(out) < kInterruptedRuns) CHECK_FALSE(fs::exists(out / "tables.csv"));
    tmp_left += temp_files_under(out);
  }
  // At least the kills before the last record must have hit a running process.
  CHECK(killed >= static_cast<int>(points.size()) - 1);
  WARN("SIGKILL points that hit a running process: " << killed << " of " << points.size()
       << "; temp files left behind: " << tmp_left);

  const CliResult final_run = complete_run(out, 1);
  CHECK(final_run.err.find("0 failed") != std::string::npos);
  require_same_as_uninterrupted(out, ref);
}

TEST_CASE("leftover temp files and truncated records from a crash are not trusted", "[cli][interrupt]") {
  const fs::path root = scratch_dir("crash-leftovers");
  const fs::path ref = root / "reference", out = root / "crashed";
  complete_run(ref, 2);
  fs::copy(ref, out, fs::copy_options::recursive);
  std::vector<fs::path> records;
  for (const auto& e : fs::directory_iterator(out / "runs")) records.push_back(e.path());
  std::sort(records.begin(), records.end());
  REQUIRE(records.size() == static_cast<std::size_t>(kInterruptedRuns));
  const std::string whole = slurp(records[1]);

  // What a kill during write_file_atomically leaves: a partial temp file (never renamed) ...
  std::ofstream(records[0].string() + ".tmp.123.0") << whole.substr(0, whole.size() / 2);
  std::ofstream(out / "manifest.json.tmp.123.1") << "{\"schema\": ";
  // ... and what a non-atomic writer or a disk error would leave: truncated and empty records.
  std::ofstream(records[1], std::ios::trunc) << whole.substr(0, whole.size() / 2);
  std::ofstream(records[2], std::ios::trunc);
  std::ofstream(records[3], std::ios::trunc) << whole.substr(0, whole.size() - 3);  // only "}\n" lost
  fs::remove(out / "timing" / records[4].filename());  // a record without its timing file is still whole
  fs::remove(out / "tables.csv");

  const CliResult r = complete_run(out, 1);
  INFO(describe(r));
  CHECK(r.err.find("formbench run: 3 run(s) done, 45 already finished, 0 failed") != std::string::npos);
  require_same_as_uninterrupted(out, ref);
  // The leftovers do not confuse the other readers of a folder either.
  const CliResult tables = run_cli({"tables", out.string()});
  INFO(describe(tables));
  CHECK(tables.exit_code == 0);
  CHECK(slurp(out / "tables.csv") == slurp(ref / "tables.csv"));
}

TEST_CASE("a record that parses but is incomplete is redone and not trusted",
          "[cli][interrupt]") {
  // A record is trusted only when it parses, carries the digest and its id, and has the means
  // the tables read (output_folder.cpp, finished_record); anything less is redone.
  const fs::path root = scratch_dir("incomplete-record");
  const fs::path ref = root / "reference", out = root / "damaged";
  complete_run(ref, 2);
  fs::copy(ref, out, fs::copy_options::recursive);
  const fs::path victim = out / "runs" / "env1__FS__all__t3.json";
  auto rec = nlohmann::json::parse(slurp(victim));
  rec.erase("means");
  std::ofstream(victim, std::ios::trunc) << rec.dump(1) << "\n";
  const CliResult r = run_cli(run_command(out, 1));
  INFO(describe(r));
  CHECK(r.exit_code == 0);
  CHECK(r.err.find(" 1 run(s) done") != std::string::npos);
  if (r.exit_code == 0) require_same_as_uninterrupted(out, ref);
}

TEST_CASE("SIGINT stops after the runs in flight and exits 130 and the rerun completes", "[cli][interrupt]") {
  const fs::path root = scratch_dir("sigint");
  const fs::path ref = root / "reference", out = root / "interrupted";
  complete_run(ref, 2);
  constexpr int kJobs = 2;
  CliProcess p(run_command(out, kJobs), root / "captures");
  REQUIRE(wait_for({"a third of the records", 0ms, kInterruptedRuns / 3}, p, out));
  const int at_signal = finished_records(out);
  p.send(SIGINT);
  const CliResult r = p.wait();
  INFO(describe(r));
  CHECK(r.signal == 0);
  CHECK(r.exit_code == 130);
  CHECK(r.err.find("formbench run: interrupted; ") != std::string::npos);
  CHECK(r.err.find("Resume with the same command: finished runs are kept.") != std::string::npos);
  const int after = finished_records(out);
  // It stopped soon: only the runs in flight (one per job, plus one the poll may have missed).
  CHECK(after >= at_signal);
  CHECK(after <= at_signal + kJobs + 1);
  CHECK(r.err.find("formbench run: " + std::to_string(after) + " run(s) done, 0 already finished") !=
        std::string::npos);
  CHECK(r.err.find(std::to_string(kInterruptedRuns - after) + " run(s) not started") != std::string::npos);
  CHECK(temp_files_under(out) == 0);
  CHECK_FALSE(fs::exists(out / "tables.csv"));
  (void)check_records_ok(out);

  const CliResult resumed = complete_run(out, 1);
  CHECK(resumed.err.find(std::to_string(kInterruptedRuns - after) + " run(s) done, " + std::to_string(after) +
                         " already finished") != std::string::npos);
  require_same_as_uninterrupted(out, ref);
}
