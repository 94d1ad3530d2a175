// One folder, one writer (lib/experiment/include/formbench/experiment/folder_lock.hpp), with real
// processes: a second `run`, `tables` or `merge` on a folder a first run is writing exits 5 naming
// the holder, `--wait` queues behind it, and the lock of a process killed with SIGKILL is taken
// over by the next run, which resumes.
#include <signal.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_process.hpp"

using namespace formbench::cli_test;
namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

// smoke.yaml at 3 trials x 2000 steps: 18 runs, several seconds at --jobs 1, so the other
// commands below start while it is still writing.
constexpr int kLockedRuns = 18;

std::vector<std::string> slow_run(const fs::path& out, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"run", (source_dir() / "configs/smoke.yaml").string(), "-q", "-j", "1",
                                   "--set", "trials=3", "--set", "steps=2000", "--out", out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

/// Wait until `out` holds `records` finished records and a lock file, while `p` runs.
bool wait_until_writing(CliProcess& p, const fs::path& out, int records) {
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (p.running() && std::chrono::steady_clock::now() < deadline) {
    if (fs::exists(out / "formbench.lock") && finished_records(out) >= records) return true;
    std::this_thread::sleep_for(1ms);
  }
  return false;
}

/// A slow run into `root`/out (output captured under `root`/captures), started and waited for
/// until it holds the lock and has finished `records` records.
struct WritingRun {
  fs::path out;
  CliProcess process;
  WritingRun(const fs::path& root, int records) : out(root / "out"), process(slow_run(out), root / "captures") {
    REQUIRE(wait_until_writing(process, out, records));
  }
};

nlohmann::json read_lock(const fs::path& out) { return nlohmann::json::parse(slurp(out / "formbench.lock")); }

std::string host_name() {
  char buf[256] = {0};
  ::gethostname(buf, sizeof buf - 1);
  return buf;
}

}  // namespace

TEST_CASE("a second run or tables on a folder in use exits 5 naming the holder, --wait queues",
          "[cli][lock]") {
  const fs::path root = scratch_dir("lock-busy");
  WritingRun writing(root, 1);
  CliProcess& first = writing.process;
  const fs::path& out = writing.out;
  const nlohmann::json lock = read_lock(out);
  CHECK(lock.at("host") == host_name());
  CHECK(lock.at("command") == "formbench run");
  CHECK(lock.at("start_time").get<std::string>().size() == 20);  // 2026-01-01T00:00:00Z
  const std::string holder = "pid " + std::to_string(lock.at("pid").get<long>()) + " on host " + host_name();

  const CliResult second = run_cli(slow_run(out));
  const CliResult tables = run_cli({"tables", out.string()});
  const CliResult dry = run_cli(slow_run(out, {"--dry-run"}));
  CliProcess waiting(slow_run(out, {"--wait"}), root / "captures");
  std::this_thread::sleep_for(300ms);
  const bool first_still_running = first.running();
  INFO("the first run must still be running when the others start: make it slower");
  REQUIRE(first_still_running);

  INFO(describe(second));
  CHECK(second.exit_code == 5);
  CHECK(second.err == "formbench: error: " + out.string() + ": the folder is in use by another formbench, " +
                          holder + " (formbench run, since " + lock.at("start_time").get<std::string>() +
                          ") (lock file " + (out / "formbench.lock").string() +
                          "): wait for it to finish, pass --wait to queue behind it, or write elsewhere with "
                          "--out\n");
  INFO(describe(tables));
  CHECK(tables.exit_code == 5);
  CHECK(tables.err.find("in use by another formbench, " + holder) != std::string::npos);
  INFO(describe(dry));
  CHECK(dry.exit_code == 0);
  CHECK(dry.out.find("in use: by " + holder) != std::string::npos);

  const CliResult first_done = first.wait();
  INFO(describe(first_done));
  CHECK(first_done.exit_code == 0);
  CHECK(first_done.err.find(std::to_string(kLockedRuns) + " run(s) done, 0 already finished") != std::string::npos);
  const CliResult queued = waiting.wait();
  INFO(describe(queued));
  CHECK(queued.exit_code == 0);
  CHECK(queued.err.find("formbench: waiting for " + holder) != std::string::npos);
  CHECK(queued.err.find("0 run(s) done, " + std::to_string(kLockedRuns) + " already finished") != std::string::npos);
  CHECK_FALSE(fs::exists(out / "formbench.lock"));

  // With the folder free, merge and tables take and release the lock like run.
  const CliResult merged = run_cli({"merge", out.string(), "--out", (root / "merged").string()});
  INFO(describe(merged));
  CHECK(merged.exit_code == 0);
  CHECK(slurp(root / "merged/tables.csv") == slurp(out / "tables.csv"));
  CHECK(run_cli({"tables", out.string()}).exit_code == 0);
  CHECK_FALSE(fs::exists(out / "formbench.lock"));
  CHECK_FALSE(fs::exists(root / "merged/formbench.lock"));
}

TEST_CASE("merge into a folder in use exits 5", "[cli][lock]") {
  const fs::path root = scratch_dir("lock-merge");
  const fs::path shard = root / "shard";
  const CliResult small = run_cli({"run", (source_dir() / "configs/smoke.yaml").string(), "-q", "--set", "steps=20",
                                   "--out", shard.string()});
  INFO(describe(small));
  REQUIRE(small.exit_code == 0);
  WritingRun writer(root, 1);
  const fs::path& out = writer.out;
  const CliResult merge = run_cli({"merge", shard.string(), "--out", out.string()});
  REQUIRE(writer.process.running());
  INFO(describe(merge));
  CHECK(merge.exit_code == 5);
  CHECK(merge.err.find("the folder is in use by another formbench") != std::string::npos);
  CHECK_FALSE(fs::exists(out / "tables.csv"));  // merge wrote nothing
}

TEST_CASE("the lock of a run killed with SIGKILL is taken over by the next run, which resumes",
          "[cli][lock]") {
  WritingRun writing(scratch_dir("lock-stale"), 3);
  CliProcess& first = writing.process;
  const fs::path& out = writing.out;
  const nlohmann::json lock = read_lock(out);
  first.send(SIGKILL);
  const CliResult killed = first.wait();
  REQUIRE(killed.signal == SIGKILL);
  const int kept = finished_records(out);
  REQUIRE(fs::exists(out / "formbench.lock"));  // nobody removed it

  const CliResult resumed = run_cli(slow_run(out));
  INFO(describe(resumed));
  CHECK(resumed.exit_code == 0);
  CHECK(resumed.err.find("formbench: note: took over the stale lock " + (out / "formbench.lock").string() +
                         " of pid " + std::to_string(lock.at("pid").get<long>()) + " on host " + host_name()) !=
        std::string::npos);
  CHECK(resumed.err.find(std::to_string(kLockedRuns - kept) + " run(s) done, " + std::to_string(kept) +
                         " already finished") != std::string::npos);
  CHECK(finished_records(out) == kLockedRuns);
  CHECK_FALSE(fs::exists(out / "formbench.lock"));
}

TEST_CASE("hand-made locks: a reused pid and an unrefreshed lock of another host are stale, a fresh one and an unreadable one are not",
          "[cli][lock]") {
  const fs::path root = scratch_dir("lock-forged");
  const fs::path out = root / "out";
  const std::vector<std::string> quick = {"run", (source_dir() / "configs/smoke.yaml").string(), "-q", "--set",
                                          "steps=10", "--out", out.string()};
  fs::create_directories(out);
  auto forge = [&](const nlohmann::json& lock) { std::ofstream(out / "formbench.lock") << lock.dump(); };

  // This test's own pid is alive, but it did not start at tick 1: the pid was "reused".
  forge({{"pid", ::getpid()}, {"host", host_name()}, {"start_time", "2020-01-01T00:00:00Z"},
         {"command", "formbench run"}, {"process_start", 1}});
  CliResult r = run_cli(quick);
  INFO(describe(r));
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("took over the stale lock") != std::string::npos);

  // A live process of this host (this test) with no start time recorded: held.
  forge({{"pid", ::getpid()}, {"host", host_name()}, {"command", "formbench run"}});
  r = run_cli(quick);
  INFO(describe(r));
  CHECK(r.exit_code == 5);

  // Another host: its pid cannot be checked from here; the lock holds while it is refreshed ...
  forge({{"pid", 999999}, {"host", "elsewhere"}, {"start_time", "2020-01-01T00:00:00Z"}, {"command", "formbench run"}});
  r = run_cli(quick);
  INFO(describe(r));
  CHECK(r.exit_code == 5);
  CHECK(r.err.find("pid 999999 on host elsewhere (formbench run, since 2020-01-01T00:00:00Z)") != std::string::npos);
  CHECK(r.err.find("a lock from another host is taken over once it has not been refreshed for 120 s") !=
        std::string::npos);
  // ... and is stale once its holder has not refreshed it for two minutes (the node died).
  fs::last_write_time(out / "formbench.lock", fs::file_time_type::clock::now() - std::chrono::minutes(5));
  r = run_cli(quick);
  INFO(describe(r));
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("took over the stale lock " + (out / "formbench.lock").string() +
                   " of pid 999999 on host elsewhere (formbench run, since 2020-01-01T00:00:00Z): it was last "
                   "refreshed ") != std::string::npos);
  CHECK(r.err.find(" s ago (its holder refreshes it every 10 s)\n") != std::string::npos);

  std::ofstream(out / "formbench.lock", std::ios::trunc) << "{\"pid\": 12";
  r = run_cli(quick);
  INFO(describe(r));
  CHECK(r.exit_code == 5);
  CHECK(r.err.find("the lock file cannot be read; if no formbench writes into " + out.string() + ", delete it") !=
        std::string::npos);

  fs::remove(out / "formbench.lock");
  r = run_cli(quick);
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("0 run(s) done, 12 already finished") != std::string::npos);
  CHECK_FALSE(fs::exists(out / "formbench.lock"));
}
