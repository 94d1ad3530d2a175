// Checksums through the real binary (docs/results.md, "Checksums"): a cache entry with one number
// changed is moved aside, run again and warned about, so the rerun's tables match the first run's
// (issue 28's scenario); a run record that fails its checksum makes tables, claims, merge and
// trial --from exit 2 naming it, and run redo it; files from before checksums are read with a note.
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "cli_process.hpp"
#include "formbench/core/checksum.hpp"

using namespace formbench::cli_test;
namespace fs = std::filesystem;

namespace {

void put_text(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
}

/// `text` with the first number after `"key":` multiplied by `factor` (one number changed, as bit
/// rot or a careless edit would), the rest byte for byte as it was.
std::string with_number_scaled(const std::string& text, const std::string& key, double factor) {
  const std::regex number("\"" + key + "\": ?(-?[0-9.eE+-]+)");
  std::smatch m;
  REQUIRE(std::regex_search(text, m, number));
  const double value = std::stod(m[1].str());
  return m.prefix().str() + "\"" + key + "\":" + nlohmann::json(value * factor).dump() + m.suffix().str();
}

CliResult must_pass(const std::vector<std::string>& args) {
  CliResult r = run_cli(args);
  INFO(describe(r));
  REQUIRE(r.exit_code == 0);
  return r;
}

std::vector<std::string> smoke_run(const fs::path& out, const fs::path& cache) {
  return {"run", smoke_config(), "-q", "--out", out.string(), "--cache", cache.string()};
}

}  // namespace

TEST_CASE("a cache entry with one number changed is not used: moved aside, warned about, run again",
          "[cli][checksum]") {
  // Issue 28: smoke with --cache into c1, one number changed in one cache file, smoke into c2.
  const fs::path root = scratch_dir("checksum-cache");
  const fs::path cache = root / "cache";
  must_pass(smoke_run(root / "c1", cache));
  fs::path entry;
  for (const auto& e : fs::directory_iterator(cache))
    if (nlohmann::json::parse(slurp(e.path())).at("method") == "FS") entry = e.path();
  REQUIRE(!entry.empty());
  const std::string original = slurp(entry);
  const std::string altered = with_number_scaled(original, "protection", 0.02);
  REQUIRE(altered != original);
  put_text(entry, altered);

  const CliResult r = must_pass(smoke_run(root / "c2", cache));
  const fs::path aside = cache / "corrupt" / entry.filename();
  CHECK(r.err.find("formbench: warning: the cache entry " + entry.string() +
                   " does not match its checksum: its content changed after formbench wrote it; moved to " +
                   aside.string() + ", running it again\n") != std::string::npos);
  CHECK(r.err.find("formbench run: cache " + cache.string() + ": 11 run(s) read, 1 stored, 1 damaged entry run again") !=
        std::string::npos);
  CHECK(slurp(aside) == altered);     // kept for inspection
  CHECK(slurp(entry) == original);    // stored afresh, byte for byte
  for (const auto& e : fs::directory_iterator(root / "c1" / "runs"))
    CHECK(slurp(root / "c2" / "runs" / e.path().filename()) == slurp(e.path()));
  const CliResult same = run_cli({"compare", (root / "c2").string(), (root / "c1").string()});
  INFO(describe(same));
  CHECK(same.exit_code == 0);
  CHECK(same.out.find("compare: no cell moved") != std::string::npos);

  // The change matters: the same entry altered with a checksum recomputed (a deliberate edit,
  // which a checksum cannot stop) is served, and compare finds env1's protection row moved (FS's
  // own cell, or, when FS is the row's best method and stays 1.00, every other method's).
  put_text(entry, formbench::with_checksum(nlohmann::json::parse(altered)).dump() + "\n");
  must_pass(smoke_run(root / "c3", cache));
  const CliResult moved = run_cli({"compare", (root / "c3").string(), (root / "c1").string()});
  INFO(describe(moved));
  CHECK(moved.exit_code == 1);
  CHECK(moved.out.find("protection,env1,") != std::string::npos);
  put_text(entry, original);

  // A cut-short entry and one without a checksum are not used either.
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(cache))
    if (e.is_regular_file()) entries.push_back(e.path());
  std::sort(entries.begin(), entries.end());
  REQUIRE(entries.size() == 12);
  const std::string first = slurp(entries[0]), second = slurp(entries[1]);
  put_text(entries[0], first.substr(0, first.size() / 2));
  nlohmann::json unchecked = nlohmann::json::parse(second);
  unchecked.erase("checksum");
  put_text(entries[1], unchecked.dump() + "\n");
  const CliResult again = must_pass(smoke_run(root / "c4", cache));
  CHECK(again.err.find(entries[0].string() + " is not valid JSON (cut short, or a byte changed); moved to") !=
        std::string::npos);
  CHECK(again.err.find(entries[1].string() + " carries no checksum; moved to") != std::string::npos);
  CHECK(slurp(entries[0]) == first);
  CHECK(slurp(entries[1]) == second);
  CHECK(slurp(root / "c4" / "tables.csv") == slurp(root / "c1" / "tables.csv"));
}

TEST_CASE("a run record that fails its checksum: tables, claims, merge, trial --from exit 2, run redoes it",
          "[cli][checksum]") {
  const fs::path root = scratch_dir("checksum-record");
  const fs::path out = root / "out";
  must_pass(small_smoke_run_args(out, {}));
  const fs::path record = out / "runs" / "env1__FS__all__t0.json";
  const std::string original = slurp(record);
  put_text(record, with_number_scaled(original, "protection", 1.5));
  const auto before = snapshot(out);

  const std::string message = "formbench: error: " + record.string() +
                              ": field 'checksum': the run record does not match its checksum: its content "
                              "changed after formbench wrote it; it is not used (formbench run on this folder "
                              "runs it again)\n";
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"tables", out.string()}, {"claims", out.string()},
        {"merge", out.string(), "--out", (root / "merged").string()}}) {
    const CliResult r = run_cli(args);
    INFO(describe(r));
    CHECK(r.exit_code == 2);
    CHECK(r.err == message);
    CHECK(snapshot(out) == before);  // nothing written, the damaged record kept as it is
  }
  CHECK_FALSE(fs::exists(root / "merged" / "tables.csv"));
  const CliResult replay = run_cli({"trial", "--from", out.string(), "--run", "env1__FS__all__t0"});
  INFO(describe(replay));
  CHECK(replay.exit_code == 2);
  CHECK(replay.err.find(record.string() + ": field 'checksum': the run record does not match its checksum") !=
        std::string::npos);

  const CliResult rerun = must_pass(small_smoke_run_args(out, {}));
  CHECK(rerun.err.find("formbench: warning: " + record.string() +
                       ": the run record does not match its checksum: its content changed after formbench "
                       "wrote it; running it again\n") != std::string::npos);
  CHECK(rerun.err.find("formbench run: 1 run(s) done, 5 already finished, 0 failed") != std::string::npos);
  CHECK(slurp(record) == original);
  must_pass({"tables", out.string()});

  // A damaged manifest: the readers exit 2 naming it, run rewrites it with a warning.
  const std::string manifest = slurp(out / "manifest.json");
  put_text(out / "manifest.json", with_number_scaled(manifest, "seed", 2));
  const CliResult tables = run_cli({"tables", out.string()});
  INFO(describe(tables));
  CHECK(tables.exit_code == 2);
  CHECK(tables.err.find((out / "manifest.json").string() +
                        ": field 'checksum': the manifest does not match its checksum") != std::string::npos);
  const CliResult rewritten = must_pass(small_smoke_run_args(out, {}));
  CHECK(rewritten.err.find("formbench: warning: " + (out / "manifest.json").string() +
                           " does not match its checksum: its content changed after formbench wrote it; it is "
                           "rewritten from the config\n") != std::string::npos);
  CHECK(rewritten.err.find("0 run(s) done, 6 already finished") != std::string::npos);
  must_pass({"tables", out.string()});
}

TEST_CASE("records and manifests written before checksums are read with a note", "[cli][checksum]") {
  const fs::path root = scratch_dir("checksum-legacy");
  const fs::path out = root / "out";
  must_pass(small_smoke_run_args(out, {}));
  const std::string tables = slurp(out / "tables.csv");
  // What an older formbench wrote: the same files without the field.
  for (const auto& e : fs::directory_iterator(out / "runs")) {
    nlohmann::json r = nlohmann::json::parse(slurp(e.path()));
    r.erase("checksum");
    put_text(e.path(), r.dump(1) + "\n");
  }
  nlohmann::json m = nlohmann::json::parse(slurp(out / "manifest.json"));
  m.erase("checksum");
  put_text(out / "manifest.json", m.dump(1) + "\n");

  const CliResult r = must_pass({"tables", out.string()});
  CHECK(r.err == "formbench: note: " + (out / "manifest.json").string() +
                     " carries no checksum (written by a formbench older than checksums) and is read unchecked\n"
                     "formbench: note: " + out.string() +
                     ": 6 run record(s) carry no checksum (written by a formbench older than checksums) and are "
                     "read unchecked; run the experiment into a new folder to have every record checked\n");
  CHECK(slurp(out / "tables.csv") == tables);
  // A resumed run keeps them (nothing to redo) and says so too.
  const CliResult resumed = must_pass(small_smoke_run_args(out, {}));
  CHECK(resumed.err.find("0 run(s) done, 6 already finished") != std::string::npos);
  CHECK(resumed.err.find("6 run record(s) carry no checksum") != std::string::npos);
  // The upgrade the note suggests: a new folder, every record checked.
  const CliResult fresh = must_pass(small_smoke_run_args(root / "new", {}));
  CHECK(fresh.err.find("carry no checksum") == std::string::npos);
  CHECK(slurp(root / "new" / "tables.csv") == tables);
}
