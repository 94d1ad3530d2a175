// `formbench run --dry-run`: the run count, the runs already done in the output folder (valid
// records of this config, as a real run would count them) and the shard split, with nothing run
// and nothing written: a missing output folder stays missing, an existing one byte-identical.
#include <catch2/catch.hpp>
#include <fstream>

#include "cli_process.hpp"

using namespace formbench::cli_test;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> smoke(const fs::path& out, const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"run", (source_dir() / "configs/smoke.yaml").string(), "-q", "-j", "1",
                                   "--set", "steps=20", "--out", out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

CliResult dry(const fs::path& out, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"--dry-run"};
  args.insert(args.end(), extra.begin(), extra.end());
  const CliResult r = run_cli(smoke(out, args));
  INFO(describe(r));
  CHECK(r.exit_code == 0);
  CHECK(r.err.empty());
  return r;
}

bool has_line(const CliResult& r, const std::string& line) {
  return ("\n" + r.out).find("\n" + line + "\n") != std::string::npos;
}

}  // namespace

TEST_CASE("run --dry-run counts runs and finished records and splits shards without writing",
          "[cli][dry-run]") {
  const fs::path root = scratch_dir("dry-run");
  const fs::path out = root / "out";

  const CliResult fresh = dry(out, {"--shard", "1/5"});
  INFO(fresh.out);
  CHECK(has_line(fresh, "runs: 12 = 1 environment(s) x 2 trial(s) x 6 (FP-AW x 3 true costs, FP, FS, AF)"));
  CHECK(has_line(fresh, "output: " + out.string() + " (does not exist yet)"));
  CHECK(has_line(fresh, "done: 0 of 12 (finished records of this config)"));
  CHECK(has_line(fresh, "to do: 12"));
  CHECK(has_line(fresh, "shard 1/5: 3 run(s), 0 done, 3 to do"));
  CHECK(has_line(fresh, "shard sizes: 0:3 1:3 2:2 3:2 4:2"));
  CHECK_FALSE(fs::exists(out));

  // Shard 1 of 3 really runs: 4 records. The dry run sees exactly those.
  const CliResult shard = run_cli(smoke(out, {"--shard", "1/3"}));
  INFO(describe(shard));
  REQUIRE(shard.exit_code == 0);
  REQUIRE(finished_records(out) == 4);
  const auto before = snapshot(out);
  const CliResult part = dry(out, {"--shard", "1/3"});
  INFO(part.out);
  CHECK(has_line(part, "output: " + out.string() + " (holds this config)"));
  CHECK(has_line(part, "done: 4 of 12 (finished records of this config)"));
  CHECK(has_line(part, "to do: 8"));
  CHECK(has_line(part, "shard 1/3: 4 run(s), 4 done, 0 to do"));
  CHECK(has_line(part, "shard sizes: 0:4 1:4 2:4"));
  CHECK(part.out.find("shard 0/") == std::string::npos);
  const CliResult other_shard = dry(out, {"--shard", "0/3"});
  CHECK(has_line(other_shard, "shard 0/3: 4 run(s), 0 done, 4 to do"));
  // A truncated record is not done (a run would redo it), whatever the file count says.
  const fs::path victim = *fs::directory_iterator(out / "runs");
  const std::string whole = slurp(victim);
  std::ofstream(victim, std::ios::trunc) << whole.substr(0, whole.size() / 2);
  CHECK(has_line(dry(out), "done: 3 of 12 (finished records of this config)"));
  std::ofstream(victim, std::ios::trunc) << whole;
  CHECK(snapshot(out) == before);

  // Another config in the folder: nothing of it counts, and the dry run says what a run would do.
  const CliResult other = run_cli({"run", (source_dir() / "configs/smoke.yaml").string(), "--dry-run", "--set",
                                   "steps=21", "--out", out.string()});
  INFO(describe(other));
  CHECK(other.exit_code == 0);
  CHECK(other.out.find("(holds another config, digest ") != std::string::npos);
  CHECK(other.out.find(": a run would refuse it without --force)") != std::string::npos);
  CHECK(has_line(other, "done: 0 of 12 (finished records of this config)"));
  CHECK(snapshot(out) == before);

  // An output path that is a file: the dry run says what a run would do (exit 4).
  std::ofstream(root / "file.txt") << "x\n";
  CHECK(has_line(dry(root / "file.txt"),
                 "output: " + (root / "file.txt").string() + " (exists and is not a folder: a run would exit 4)"));

  // Bad input is still refused first.
  const CliResult bad = run_cli(smoke(out, {"--dry-run", "--set", "trials=0"}));
  CHECK(bad.exit_code == 2);
  CHECK(snapshot(out) == before);
}
