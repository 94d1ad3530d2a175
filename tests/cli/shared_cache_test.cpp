// One cache, two writers: two `formbench run` processes on different output folders and one
// --cache folder at once (a lab's network drive, a CI cache). Both finish; every entry is whole and
// passes its checksum; each entry is byte-identical to the one a lone run stores, so where both
// processes computed a run (their summary lines say how often) the two records were identical.
#include <catch2/catch.hpp>
#include <map>
#include <regex>
#include <thread>

#include "cli_process.hpp"
#include "formbench/core/checksum.hpp"

using namespace formbench::cli_test;
namespace fs = std::filesystem;

namespace {

// smoke.yaml with 8 trials of 100 steps: 48 runs.
constexpr int kSharedRuns = 48;

std::vector<std::string> shared_run(const fs::path& out, const fs::path& cache, int jobs) {
  return {"run", smoke_config(), "-q", "-j", std::to_string(jobs), "--set", "trials=8", "--set", "steps=100",
          "--out", out.string(), "--cache", cache.string()};
}

/// The "N run(s) read, M stored" of a run's cache summary line.
std::pair<int, int> cache_counts(const CliResult& r) {
  std::smatch m;
  const std::regex line(": ([0-9]+) run\\(s\\) read, ([0-9]+) stored, 0 damaged entries run again");
  if (!std::regex_search(r.err, m, line)) return {-1, -1};
  return {std::stoi(m[1].str()), std::stoi(m[2].str())};
}

}  // namespace

TEST_CASE("two runs sharing one cache at once both finish with whole, identical entries", "[cli][cache]") {
  const fs::path root = scratch_dir("shared-cache");
  const CliResult alone = run_cli(shared_run(root / "alone", root / "alone-cache", 2));
  INFO(describe(alone));
  REQUIRE(alone.exit_code == 0);
  const auto reference = json_files(root / "alone-cache");
  REQUIRE(reference.size() == kSharedRuns);

  // Started together (the same runs in the same order, so they race for every entry), then staggered
  // (the second reads what the first stored while the first is still storing).
  int computed_twice = 0;
  for (const auto& [round, stagger] : {std::pair{"together", 0}, std::pair{"staggered", 150}}) {
    INFO(round);
    const fs::path dir = root / round, cache = dir / "cache";
    CliProcess a(shared_run(dir / "a", cache, 1), dir / "captures");
    if (stagger > 0) std::this_thread::sleep_for(std::chrono::milliseconds(stagger));
    CliProcess b(shared_run(dir / "b", cache, 2), dir / "captures");
    const CliResult ra = a.wait(), rb = b.wait();
    INFO(describe(ra) << "\n" << describe(rb));
    REQUIRE(ra.exit_code == 0);
    REQUIRE(rb.exit_code == 0);
    CHECK(ra.err.find("warning") == std::string::npos);
    CHECK(rb.err.find("warning") == std::string::npos);
    const auto [read_a, stored_a] = cache_counts(ra);
    const auto [read_b, stored_b] = cache_counts(rb);
    CHECK(read_a + stored_a == kSharedRuns);
    CHECK(read_b + stored_b == kSharedRuns);
    // Every run was computed by one of them at least; what both computed was stored twice.
    CHECK(stored_a + stored_b >= kSharedRuns);
    computed_twice += stored_a + stored_b - kSharedRuns;
    WARN(round << ": first process computed " << stored_a << " and read " << read_a << ", second computed "
               << stored_b << " and read " << read_b << "; " << stored_a + stored_b - kSharedRuns
               << " run(s) computed by both");

    const auto entries = json_files(cache);
    CHECK(entries == reference);  // whole, and whoever wrote each, byte-identical to a lone run's
    for (const auto& [name, text] : entries)
      CHECK(formbench::check_json_text(text).state == formbench::CheckedJson::State::kValid);
    CHECK_FALSE(fs::exists(cache / "corrupt"));
    for (const auto& e : fs::directory_iterator(cache)) CHECK(e.path().extension() == ".json");  // no temp file
    for (const char* out : {"a", "b"}) {
      CHECK(slurp(dir / out / "tables.csv") == slurp(root / "alone" / "tables.csv"));
      CHECK(json_files(dir / out / "runs") == json_files(root / "alone" / "runs"));
    }
  }
  // Not a requirement (it depends on timing), but the test is only worth its time if the two
  // processes did race for some entries: say how often they did.
  WARN("runs computed by both processes over the two rounds: " << computed_twice);
}
