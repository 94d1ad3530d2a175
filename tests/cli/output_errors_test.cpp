// Outputs that cannot be written exit 4 with "cannot write output: PATH: what: OS error", not 3
// ("internal error") and not 2 (the input is fine): an output path that is a file, a full disk (a
// tiny tmpfs) and a read-only folder (a read-only bind mount). The records finished before the
// failure stay valid, and once there is room the same command resumes to the results of a run that
// never failed. The mounts need root and permission to mount; without them those cases are
// skipped with a warning.
#include <sys/mount.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_process.hpp"

using namespace formbench::cli_test;
namespace fs = std::filesystem;

namespace {

constexpr int kSmokeRuns = 12;  // smoke.yaml

std::vector<std::string> smoke_run(const fs::path& out, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"run", (source_dir() / "configs/smoke.yaml").string(), "-q", "-j", "1",
                                   "--set", "steps=30", "--out", out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

void check_output_error(const CliResult& r, const std::string& path_and_reason) {
  INFO(describe(r));
  CHECK(r.signal == 0);
  CHECK(r.exit_code == 4);
  CHECK(r.out.empty());
  CHECK(r.err.rfind("formbench: error: cannot write output: " + path_and_reason, 0) == 0);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.err.find("internal error") == std::string::npos);
}

/// A mount made by the test, undone (lazily) however the test ends.
class ScopedMount {
 public:
  /// Mounts or returns with ok() false and why() set (not root, or no permission to mount).
  ScopedMount(const char* source, const fs::path& target, const char* type, unsigned long flags, const char* data)
      : target_(target) {
    if (::geteuid() != 0) {
      why_ = "not root";
      return;
    }
    if (::mount(source, target.c_str(), type, flags, data) != 0) {
      why_ = std::string("mount failed: ") + std::strerror(errno);
      return;
    }
    mounted_ = true;
  }
  ~ScopedMount() {
    if (mounted_) ::umount2(target_.c_str(), MNT_DETACH);
  }
  bool ok() const { return mounted_; }
  const std::string& why() const { return why_; }
  /// mount(2) with MS_REMOUNT on the same target; false on failure.
  bool remount(unsigned long flags, const char* data) {
    return ::mount(nullptr, target_.c_str(), nullptr, MS_REMOUNT | flags, data) == 0;
  }

 private:
  fs::path target_;
  bool mounted_ = false;
  std::string why_;
};

}  // namespace

TEST_CASE("an output path that is a file exits 4 naming it", "[cli][output-error]") {
  const fs::path root = scratch_dir("output-is-file");
  std::ofstream(root / "file.txt") << "not a folder\n";
  check_output_error(run_cli(smoke_run(root / "file.txt")), (root / "file.txt").string() + ": exists and is not a folder");
  check_output_error(run_cli(smoke_run(root / "file.txt/sub")),
                     (root / "file.txt/sub").string() + ": cannot create the output folder: Not a directory");
  // A file where the run's records go.
  fs::create_directories(root / "out");
  std::ofstream(root / "out/runs") << "in the way\n";
  check_output_error(run_cli(smoke_run(root / "out")), (root / "out/runs").string() + ": exists and is not a folder");
  CHECK(slurp(root / "file.txt") == "not a folder\n");
  CHECK(slurp(root / "out/runs") == "in the way\n");
  // merge's output too (its shard is fine).
  fs::remove(root / "out/runs");
  const CliResult ok = run_cli(smoke_run(root / "out"));
  INFO(describe(ok));
  REQUIRE(ok.exit_code == 0);
  check_output_error(run_cli({"merge", (root / "out").string(), "--out", (root / "file.txt").string()}),
                     (root / "file.txt").string() + ": exists and is not a folder");
}

TEST_CASE("a full disk exits 4, keeps the finished records valid, and a rerun with room resumes",
          "[cli][output-error]") {
  const fs::path root = scratch_dir("disk-full");
  const fs::path reference = root / "reference", disk = root / "disk";
  const CliResult ref = run_cli(smoke_run(reference));
  INFO(describe(ref));
  REQUIRE(ref.exit_code == 0);

  fs::create_directories(disk);
  // 64 KiB: the manifest (~12 KB), the lock and a few records (one 4 KiB page each) fit, 12 do not.
  ScopedMount tmpfs("tmpfs", disk, "tmpfs", 0, "size=64k");
  if (!tmpfs.ok()) {
    WARN("skipped: cannot mount a tmpfs (" << tmpfs.why() << ")");
    return;
  }
  const fs::path out = disk / "out";
  const CliResult full = run_cli(smoke_run(out));
  INFO(describe(full));
  CHECK(full.exit_code == 4);
  CHECK(full.err.rfind("formbench: error: cannot write output: " + out.string() + "/", 0) == 0);
  CHECK(full.err.find(": No space left on device\n") != std::string::npos);
  const int kept = check_records_ok(out);
  CHECK(kept >= 1);
  CHECK(kept < kSmokeRuns);
  CHECK_FALSE(fs::exists(out / "tables.csv"));
  CHECK_FALSE(fs::exists(out / "formbench.lock"));

  // Make room: the same command resumes and ends where an undisturbed run does.
  REQUIRE(tmpfs.remount(0, "size=4m"));
  const CliResult resumed = run_cli(smoke_run(out));
  INFO(describe(resumed));
  CHECK(resumed.exit_code == 0);
  CHECK(resumed.err.find(std::to_string(kSmokeRuns - kept) + " run(s) done, " + std::to_string(kept) +
                         " already finished, 0 failed") != std::string::npos);
  CHECK(slurp(out / "tables.csv") == slurp(reference / "tables.csv"));
  for (const auto& e : fs::directory_iterator(reference / "runs")) {
    INFO(e.path().filename().string());
    CHECK(slurp(out / "runs" / e.path().filename()) == slurp(e.path()));
  }
}

TEST_CASE("a read-only output folder exits 4, and the run resumes once it is writable", "[cli][output-error]") {
  const fs::path root = scratch_dir("read-only");
  const fs::path out = root / "out";
  const CliResult half = run_cli(smoke_run(out, {"--shard", "0/2"}));
  INFO(describe(half));
  REQUIRE(half.exit_code == 0);
  const auto before = snapshot(out);
  {
    ScopedMount bind(out.c_str(), out, nullptr, MS_BIND, nullptr);
    if (!bind.ok()) {
      WARN("skipped: cannot bind-mount (" << bind.why() << ")");
      return;
    }
    if (!bind.remount(MS_BIND | MS_RDONLY, nullptr)) {
      WARN("skipped: cannot remount read-only (" << std::strerror(errno) << ")");
      return;
    }
    check_output_error(run_cli(smoke_run(out)),
                       out.string() + ": the output folder is not writable: Read-only file system");
    check_output_error(run_cli({"tables", out.string()}),
                       (out / "formbench.lock").string() + ": cannot create the lock file: Read-only file system");
    CHECK(snapshot(out) == before);
  }
  const CliResult resumed = run_cli(smoke_run(out));
  INFO(describe(resumed));
  CHECK(resumed.exit_code == 0);
  CHECK(resumed.err.find("6 run(s) done, 6 already finished, 0 failed") != std::string::npos);
}
