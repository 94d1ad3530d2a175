// Interrupted at random: `formbench run --cache` killed with SIGKILL at seeded random moments, at
// least 50 times over one experiment of 102 runs, resumed each time. After every kill each record
// and cache entry left is whole and passes its checksum; at the end the tables, every record and
// every cache entry are byte-identical to an uninterrupted run's, no lock or temp file is left in
// the folder, and no run has two records (docs/reliability.md).
#include <signal.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <nlohmann/json.hpp>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "cli_process.hpp"
#include "formbench/core/checksum.hpp"

using namespace formbench::cli_test;
namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

// smoke.yaml with 17 trials of 10 steps: 6 x 17 = 102 runs, each a few milliseconds, so a run's
// time goes to writing its record, timing file and cache entry (three fsyncs).
constexpr int kSoakRuns = 102;
constexpr int kKills = 50;

std::vector<std::string> soak_run(const fs::path& out, const fs::path& cache, int jobs) {
  return {"run", smoke_config(), "-q", "-j", std::to_string(jobs), "--set", "trials=17", "--set", "steps=10",
          "--out", out.string(), "--cache", cache.string()};
}

/// Every record of the folder and entry of the cache is whole and passes its checksum.
void check_whole(const fs::path& dir, std::vector<std::string>& problems) {
  for (const auto& [name, text] : json_files(dir))
    if (formbench::check_json_text(text).state != formbench::CheckedJson::State::kValid)
      problems.push_back((dir / name).string() + " is not whole and checked");
}

}  // namespace

TEST_CASE("SIGKILL at 50 random moments of a cached run, resumed each time, gives the uninterrupted results",
          "[cli][interrupt][soak]") {
  const auto start = std::chrono::steady_clock::now();
  const fs::path root = scratch_dir("kill-soak");
  const fs::path ref = root / "reference", out = root / "killed", cache = root / "cache";
  const auto t0 = std::chrono::steady_clock::now();
  const CliResult clean = run_cli(soak_run(ref, root / "reference-cache", 2));
  const auto uninterrupted = std::chrono::steady_clock::now() - t0;
  INFO(describe(clean));
  REQUIRE(clean.exit_code == 0);
  REQUIRE(json_files(ref / "runs").size() == kSoakRuns);
  REQUIRE(json_files(root / "reference-cache").size() == kSoakRuns);

  // Each attempt is killed either after a random delay (the start: loading, the lock, the manifest,
  // the first records) or once a random number of new records exist (spread over the whole batch),
  // and at a random sub-millisecond offset after that, so it lands anywhere inside a write.
  std::mt19937 rng(28);
  const auto max_delay = std::chrono::duration_cast<std::chrono::microseconds>(uninterrupted) / 4;
  int kills = 0, attempts = 0, completed = 0;
  std::vector<std::string> problems;
  std::size_t records_before = 0;
  while (kills < kKills && attempts < 4 * kKills) {
    ++attempts;
    const int jobs = 1 + static_cast<int>(rng() % 2);
    const bool by_time = rng() % 3 == 0;
    const auto delay = std::chrono::microseconds(rng() % (max_delay.count() + 1));
    const std::size_t target = records_before + 1 + rng() % 4;
    const auto offset = std::chrono::microseconds(rng() % 1000);
    CliProcess p(soak_run(out, cache, jobs), root / "captures");
    const auto began = std::chrono::steady_clock::now();
    while (p.running()) {
      if (by_time ? std::chrono::steady_clock::now() - began >= delay
                  : json_files(out / "runs").size() >= target)
        break;
      std::this_thread::sleep_for(100us);
    }
    std::this_thread::sleep_for(offset);
    p.send(SIGKILL);
    const CliResult r = p.wait();
    if (r.signal == SIGKILL) {
      ++kills;
    } else if (r.exit_code == 0) {
      ++completed;  // it finished first: start over on a fresh folder (the cache stays)
      fs::remove_all(out);
    } else {
      problems.push_back("attempt " + std::to_string(attempts) + ": " + describe(r));
    }
    check_whole(out / "runs", problems);
    check_whole(cache, problems);
    const std::size_t records = json_files(out / "runs").size();
    if (r.signal == SIGKILL && records < records_before)
      problems.push_back("attempt " + std::to_string(attempts) + " lost records");
    records_before = fs::exists(out) ? records : 0;
  }
  std::ostringstream what;
  for (const auto& p : problems) what << p << "\n";
  INFO(what.str());
  CHECK(problems.empty());
  CHECK(kills >= kKills);
  const int cache_temp_files = temp_files_under(cache);

  const CliResult final_run = run_cli(soak_run(out, cache, 2));
  INFO(describe(final_run));
  REQUIRE(final_run.exit_code == 0);
  for (const char* t : {"tables.csv", "tables.json", "tables.md"}) {
    INFO(t);
    CHECK(slurp(out / t) == slurp(ref / t));
  }
  CHECK(json_files(out / "runs") == json_files(ref / "runs"));
  std::map<std::string, std::string> entries = json_files(cache);
  CHECK(entries == json_files(root / "reference-cache"));
  // One record per run: the manifest's ids, each once in runs/ and in runs.csv.
  const auto manifest = nlohmann::json::parse(slurp(out / "manifest.json"));
  std::set<std::string> ids;
  for (const auto& r : manifest.at("runs")) ids.insert(r.at("id").get<std::string>());
  CHECK(ids.size() == kSoakRuns);
  std::set<std::string> files;
  for (const auto& e : fs::directory_iterator(out / "runs")) files.insert(e.path().stem().string());
  CHECK(files == ids);
  std::istringstream csv(slurp(out / "runs.csv"));
  std::string line;
  std::getline(csv, line);
  std::multiset<std::string> rows;
  while (std::getline(csv, line)) rows.insert(line.substr(0, line.find(',')));
  CHECK(rows == std::multiset<std::string>(ids.begin(), ids.end()));
  CHECK_FALSE(fs::exists(out / "formbench.lock"));
  CHECK(temp_files_under(out) == 0);
  WARN(kills << " SIGKILLs in " << attempts << " attempts (" << completed << " finished before the kill), "
             << cache_temp_files << " temp file(s) left in the cache by kills; "
             << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s");
}
