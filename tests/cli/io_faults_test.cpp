// I/O faults the way SQLite tests them: every open, write, fsync, rename, mkdir and read that a
// formbench command makes is failed in turn, one per process, with each errno that matters, through
// libfiu's POSIX wrappers and the counting helper io_fault_preload.cpp. Commands: a small smoke run
// (with and without --cache), merge, tables and claims. Each time (docs/reliability.md):
//   - the exit code is the documented one: the clean run's, or 4 with one line naming the path and
//     the OS error; EINTR is retried, so it changes nothing at all;
//   - a fault that does not stop the command (a cache that cannot be read or written) leaves a
//     warning naming the path and the OS error, and results byte-identical to a clean run;
//   - no temp file and no lock file is left, and no finished record (runs/, cache) is lost or
//     changed: every record there is byte-identical to the clean run's;
//   - the same command rerun without faults exits as the clean run did, with tables (and
//     claims.json) byte-identical to it.
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "cli_process.hpp"

using namespace formbench::cli_test;
namespace fs = std::filesystem;

namespace {

struct FaultPoint {
  const char* function;
  const char* libfiu_name;
  std::vector<int> errnos;  ///< the errors each call can really return (its man page), EINTR where it may
};

const std::vector<FaultPoint>& fault_points() {
  static const std::vector<FaultPoint> points = {
      {"open", "posix/io/oc/open", {ENOSPC, EACCES, EROFS, EINTR}},
      {"write", "posix/io/rw/write", {ENOSPC, EIO, EINTR}},
      {"fsync", "posix/io/sync/fsync", {EIO, ENOSPC, EROFS, EINTR}},
      {"rename", "posix/io/dir/rename", {ENOSPC, EACCES, EROFS}},
      {"mkdir", "posix/io/dir/mkdir", {ENOSPC, EACCES, EROFS}},
      {"read", "posix/io/rw/read", {EIO, EINTR}},
  };
  return points;
}

const char* errno_name(int e) {
  switch (e) {
    case ENOSPC: return "ENOSPC";
    case EIO: return "EIO";
    case EACCES: return "EACCES";
    case EROFS: return "EROFS";
    case EINTR: return "EINTR";
    default: return "?";
  }
}

/// A folder on tmpfs when there is one: fsync is then free, and the test's thousands of small
/// writes cost CPU only (on the disk each fsync takes milliseconds).
fs::path fast_scratch_dir(const std::string& name) {
  const fs::path shm = "/dev/shm";
  if (fs::is_directory(shm) && ::access(shm.c_str(), W_OK) == 0) {
    const fs::path d = shm / ("formbench-cli-" + std::to_string(::getpid())) / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }
  return scratch_dir(name);
}

// smoke.yaml, 20 steps, 1 trial, protection only: FP-AW, FP, FS, AF, 4 runs, --jobs 1 (so the
// order of the calls, and so the n-th, is the same in every process).
std::vector<std::string> run_args(const fs::path& out) {
  return {"run", smoke_config(), "-q", "-j", "1", "--set", "steps=20", "--set", "trials=1",
          "--set", "true_costs=[protection]", "--out", out.string()};
}

std::vector<std::string> plus(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// One command under test: how its folder is laid out before, and what it runs.
struct Scenario {
  std::string name;
  std::function<void(const fs::path& dir)> prepare;
  std::function<std::vector<std::string>(const fs::path& dir)> command;
  bool claims = false;  ///< compare claims.json too
};

/// The clean results every case is compared with.
struct Reference {
  std::map<std::string, std::string> tables;   ///< tables.{csv,json,md}
  std::map<std::string, std::string> records;  ///< runs/<id>.json by file name
  std::map<std::string, std::string> cache;    ///< cache entries by file name
  std::string claims;                          ///< claims.json without its folder and claims file fields
};

/// claims.json without what depends on where its folder is: the folder's name, and the claims
/// file by its path from the folder.
std::string claims_without_folder(const fs::path& file) {
  nlohmann::json j = nlohmann::json::parse(slurp(file), nullptr, false);
  if (j.is_discarded() || !j.is_object()) return "unparsable: " + slurp(file);
  j.erase("folder");
  j.erase("claims_file");
  return j.dump();
}

std::map<std::string, std::string> files_in(const fs::path& dir) {
  std::map<std::string, std::string> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file()) files[e.path().filename().string()] = slurp(e.path());
  return files;
}

/// Every record under `dir` (runs/*.json of any folder, and the cache's entries), by path.
std::map<std::string, std::string> records_under(const fs::path& dir) {
  std::map<std::string, std::string> records;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec)) {
    if (!e.is_regular_file() || e.path().extension() != ".json") continue;
    const std::string parent = e.path().parent_path().filename().string();
    if (parent == "runs" || parent == "cache") records[fs::relative(e.path(), dir).string()] = slurp(e.path());
  }
  return records;
}

/// What a case found wrong, one line each ("" = nothing).
struct Findings {
  std::vector<std::string> lines;
  void add(const std::string& what) { lines.push_back(what); }
};

void check_no_leftovers(const fs::path& dir, const char* when, Findings& f) {
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.find(".tmp.") != std::string::npos) f.add(std::string(when) + ": temp file left: " + e.path().string());
    if (name == "formbench.lock") f.add(std::string(when) + ": lock file left: " + e.path().string());
    if (name == "corrupt") f.add(std::string(when) + ": a cache entry was moved aside: " + e.path().string());
  }
}

/// Every record under `dir` is the clean run's, byte for byte; those of `before` are all still there.
void check_records(const fs::path& dir, const std::map<std::string, std::string>& before, const Reference& ref,
                   const char* when, Findings& f) {
  const auto now = records_under(dir);
  for (const auto& [path, text] : before) {
    const auto it = now.find(path);
    if (it == now.end()) f.add(std::string(when) + ": record lost: " + path);
    else if (it->second != text) f.add(std::string(when) + ": record changed: " + path);
  }
  for (const auto& [path, text] : now) {
    const fs::path p(path);
    const bool in_cache = p.parent_path().filename() == "cache";
    const auto& expected = in_cache ? ref.cache : ref.records;
    const auto it = expected.find(p.filename().string());
    if (it == expected.end()) f.add(std::string(when) + ": unexpected record " + path);
    else if (it->second != text) f.add(std::string(when) + ": record differs from the clean run's: " + path);
  }
}

/// The command's results are the clean run's: tables (and claims.json), and all its records.
void check_results(const fs::path& dir, const Scenario& s, const Reference& ref, const char* when, Findings& f) {
  const fs::path out = dir / "out";
  for (const auto& [name, text] : ref.tables)
    if (slurp(out / name) != text) f.add(std::string(when) + ": " + name + " differs from the clean run's");
  if (s.claims && claims_without_folder(out / "claims.json") != ref.claims)
    f.add(std::string(when) + ": claims.json differs from the clean run's");
  for (const auto& [name, text] : ref.records)
    if (slurp(out / "runs" / name) != text) f.add(std::string(when) + ": runs/" + name + " missing or different");
}

/// "formbench: error: cannot write output: /path...: action: OS error" (or "cannot read:").
void check_error_line(const CliResult& r, int err, Findings& f) {
  std::istringstream lines(r.err);
  std::string line;
  int errors = 0;
  bool named = false;
  while (std::getline(lines, line)) {
    if (line.rfind("formbench: error: ", 0) != 0) continue;
    ++errors;
    for (const char* prefix : {"formbench: error: cannot write output: /", "formbench: error: cannot read: /"})
      if (line.rfind(prefix, 0) == 0 && line.find(std::string(": ") + std::strerror(err)) != std::string::npos)
        named = true;
  }
  if (errors != 1) f.add("exit 4 with " + std::to_string(errors) + " error lines");
  if (!named) f.add("exit 4 without a line naming an absolute path and '" + std::string(std::strerror(err)) + "'");
}

/// A warning of an absorbed fault names the path and the OS error.
void check_warnings(const CliResult& r, int err, Findings& f) {
  std::istringstream lines(r.err);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("formbench: warning: ", 0) != 0) continue;
    if (err == EINTR || line.find(std::strerror(err)) == std::string::npos || line.find('/') == std::string::npos)
      f.add("warning without the path and the OS error: " + line);
  }
}

struct Case {
  const Scenario* scenario;
  const FaultPoint* point;
  int err;
  long n;
};

std::string fault_env(const Case& c) {
  return "FORMBENCH_FAULT=" + std::string(c.point->libfiu_name) + " " + std::to_string(c.n) + " " +
         std::to_string(c.err);
}

std::vector<std::string> preload_env(const std::string& fault, const fs::path& report) {
  return {"LD_PRELOAD=" + std::string(FORMBENCH_IO_FAULT_PRELOAD), fault,
          "FORMBENCH_FAULT_REPORT=" + report.string(),
          // A sanitizer build's runtime would refuse to come after the preloaded helpers.
          "ASAN_OPTIONS=verify_asan_link_order=0"};
}

/// "calls=N injected=B" of the helper's report; calls -1 when there is none (it did not exit).
std::pair<long, bool> read_report(const fs::path& report) {
  long calls = -1;
  int injected = 0;
  std::sscanf(slurp(report).c_str(), "calls=%ld injected=%d", &calls, &injected);
  return {calls, injected == 1};
}

/// One case: prepare, fail call n, check, rerun clean, check again.
Findings run_case(const Case& c, const fs::path& dir, const fs::path& report, const Reference& ref,
                  int clean_exit) {
  Findings f;
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::remove(report);
  c.scenario->prepare(dir);
  const auto before = records_under(dir);
  const CliResult r = run_cli(c.scenario->command(dir), {}, preload_env(fault_env(c), report));
  const auto [calls, injected] = read_report(report);
  if (!injected) f.add("the fault was not injected (the helper saw " + std::to_string(calls) + " calls)");
  if (r.signal != 0) f.add("ended by signal " + std::to_string(r.signal));
  if (r.err.find("internal error") != std::string::npos || r.err.find("terminate") != std::string::npos)
    f.add("internal error");
  if (r.exit_code == 4 && c.err != EINTR) {
    check_error_line(r, c.err, f);
  } else if (r.exit_code == clean_exit) {
    check_warnings(r, c.err, f);
    check_results(dir, *c.scenario, ref, "faulted run exited as a clean one", f);
  } else {
    f.add("exit " + std::to_string(r.exit_code) + ", expected " + std::to_string(clean_exit) +
          (c.err == EINTR ? " (EINTR is retried)" : " or 4"));
  }
  check_no_leftovers(dir, "after the fault", f);
  check_records(dir, before, ref, "after the fault", f);

  const auto kept = records_under(dir);
  const CliResult rerun = run_cli(c.scenario->command(dir));
  if (rerun.exit_code != clean_exit) f.add("rerun exit " + std::to_string(rerun.exit_code) + ": " + rerun.err);
  check_results(dir, *c.scenario, ref, "rerun", f);
  check_no_leftovers(dir, "after the rerun", f);
  check_records(dir, kept, ref, "after the rerun", f);
  if (!f.lines.empty()) f.lines.insert(f.lines.begin(), describe(r));
  return f;
}

}  // namespace

TEST_CASE("I/O faults: every open, write, fsync, rename, mkdir and read fails in turn", "[cli][io_faults]") {
  const std::string preload = FORMBENCH_IO_FAULT_PRELOAD;
  INFO("libfiu was not found when the build was configured: apt-get install libfiu-dev fiu-utils "
       "(scripts/setup.sh does, as root), then reconfigure");
  REQUIRE_FALSE(preload.empty());
  for (const std::string& lib : {preload.substr(0, preload.find(':')), preload.substr(preload.find(':') + 1)}) {
    INFO(lib);
    REQUIRE(fs::is_regular_file(lib));
  }
  const auto start = std::chrono::steady_clock::now();
  const fs::path root = fast_scratch_dir("io-faults");
  const fs::path t = root / "templates";

  // The clean results, and the folders the commands start from.
  auto clean = [&](const std::vector<std::string>& args) {
    const CliResult r = run_cli(args);
    INFO(describe(r));
    REQUIRE(r.exit_code == 0);
  };
  clean(run_args(t / "clean"));
  clean(plus(run_args(t / "full-run"), {"--cache", (t / "full-cache").string()}));
  clean(plus(run_args(t / "shard0"), {"--shard", "0/2"}));
  clean(plus(run_args(t / "shard1"), {"--shard", "1/2"}));
  clean(plus(run_args(t / "half-run"), {"--shard", "0/2", "--cache", (t / "half-cache").string()}));
  // A claims file of the claims_cli_test kind, with few resamples: the bootstrap costs CPU, not I/O.
  const fs::path claims_file = t / "claims.yaml";
  std::ofstream(claims_file) << "bootstrap: {resamples: 100, seed: 5}\n"
                                "claims:\n"
                                "  - id: fs-vs-af\n"
                                "    text: \"FS's protection total is at most 1000 times AF's\"\n"
                                "    kind: ratio\n"
                                "    parameters: {true_cost: protection, method: FS, reference: AF}\n"
                                "    threshold: 1000\n"
                                "    holds_if: at_most\n"
                                "    required: true\n";
  fs::copy(t / "clean", t / "claims", fs::copy_options::recursive);
  const CliResult claims = run_cli({"claims", (t / "claims").string(), claims_file.string()});
  INFO(describe(claims));
  REQUIRE(claims.exit_code == 0);
  Reference ref;
  for (const char* name : {"tables.csv", "tables.json", "tables.md"}) ref.tables[name] = slurp(t / "clean" / name);
  ref.records = files_in(t / "clean" / "runs");
  ref.cache = files_in(t / "full-cache");
  ref.claims = claims_without_folder(t / "claims" / "claims.json");
  REQUIRE(ref.records.size() == 4);
  REQUIRE(ref.cache.size() == 4);
  REQUIRE(files_in(t / "half-cache").size() == 2);
  CHECK(files_in(t / "full-run" / "runs") == ref.records);

  auto copy = [&](const char* from, const fs::path& to) { fs::copy(t / from, to, fs::copy_options::recursive); };
  const std::vector<Scenario> scenarios = {
      {"run", [](const fs::path&) {}, [](const fs::path& d) { return run_args(d / "out"); }},
      {"run --cache (2 of 4 runs cached)", [&](const fs::path& d) { copy("half-cache", d / "cache"); },
       [](const fs::path& d) { return plus(run_args(d / "out"), {"--cache", (d / "cache").string()}); }},
      {"merge (2 shards)",
       [&](const fs::path& d) {
         copy("shard0", d / "s0");
         copy("shard1", d / "s1");
       },
       [](const fs::path& d) {
         return std::vector<std::string>{"merge", (d / "s0").string(), (d / "s1").string(), "--out", (d / "out").string()};
       }},
      {"tables",
       [&](const fs::path& d) {
         copy("clean", d / "out");
         for (const char* name : {"tables.csv", "tables.json", "tables.md", "runs.csv"}) fs::remove(d / "out" / name);
       },
       [](const fs::path& d) { return std::vector<std::string>{"tables", (d / "out").string()}; }},
      {"claims", [&](const fs::path& d) { copy("clean", d / "out"); },
       [&](const fs::path& d) { return std::vector<std::string>{"claims", (d / "out").string(), claims_file.string()}; },
       true},
  };
  auto clean_exit = [](const Scenario&) { return 0; };

  // Count each command's calls of each function (the helper with n = 0 fails none), then fail each.
  std::vector<Case> cases;
  std::map<std::string, std::map<std::string, long>> calls;
  for (const Scenario& s : scenarios) {
    for (const FaultPoint& p : fault_points()) {
      const fs::path dir = root / "count";
      fs::remove_all(dir);
      fs::create_directories(dir);
      s.prepare(dir);
      const CliResult r =
          run_cli(s.command(dir), {}, preload_env("FORMBENCH_FAULT=" + std::string(p.libfiu_name) + " 0 0", root / "count.report"));
      INFO(s.name << ", counting " << p.function << ": " << describe(r));
      REQUIRE(r.exit_code == clean_exit(s));
      const long n = read_report(root / "count.report").first;
      REQUIRE(n >= 0);
      calls[s.name][p.function] = n;
      for (int err : p.errnos)
        for (long k = 1; k <= n; ++k) cases.push_back({&s, &p, err, k});
    }
  }

  // Two workers, each in its own folder; Catch2's checks stay on this thread.
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::vector<std::string> failures;
  int failed_cases = 0;
  auto worker = [&](int w) {
    const fs::path dir = root / ("case" + std::to_string(w)), report = root / ("report" + std::to_string(w));
    for (std::size_t i = next++; i < cases.size(); i = next++) {
      const Case& c = cases[i];
      const Findings f = run_case(c, dir, report, ref, clean_exit(*c.scenario));
      if (f.lines.empty()) continue;
      std::lock_guard<std::mutex> lock(mutex);
      ++failed_cases;
      if (failures.size() > 40) continue;
      failures.push_back("== " + c.scenario->name + ": call " + std::to_string(c.n) + " of " + c.point->function +
                         " fails with " + errno_name(c.err));
      failures.insert(failures.end(), f.lines.begin(), f.lines.end());
    }
  };
  std::thread second(worker, 1);
  worker(0);
  second.join();

  std::ostringstream summary;
  summary << cases.size() << " injected failures, " << failed_cases << " failing; calls per command:";
  for (const Scenario& s : scenarios) {
    summary << "\n  " << s.name << ":";
    for (const FaultPoint& p : fault_points()) summary << " " << p.function << " " << calls[s.name][p.function];
  }
  summary << "\nwall time " << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s";
  WARN(summary.str());
  std::string report;
  for (const auto& line : failures) report += line + "\n";
  INFO(report);
  CHECK(failed_cases == 0);
  CHECK(cases.size() >= 500);
  fs::remove_all(root);
}
