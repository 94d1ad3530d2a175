#pragma once
// Running the built formbench CLI from a test: as a child process with its stdout and stderr
// captured in files (no pipes, so a chatty child can never block), optionally in the background
// so a test can signal it part way through a run.
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace formbench::cli_test {

/// How a child ended and what it printed.
struct CliResult {
  int exit_code = -1;     ///< exit status when the child exited normally, else -1
  int signal = 0;         ///< the signal that ended it, 0 when it exited normally
  std::string out, err;   ///< everything written to stdout and stderr
  std::string command;    ///< the command line, for failure messages
};

/// A started child process. Destruction kills (SIGKILL) and reaps a child still running.
class CliProcess {
 public:
  /// Start FORMBENCH_BINARY with `args` in folder `cwd` ("" = the test's folder) and the test's
  /// environment plus `env` ("NAME=value" each); output goes to files in `capture_dir`.
  CliProcess(const std::vector<std::string>& args, const std::filesystem::path& capture_dir,
             const std::filesystem::path& cwd = {}, const std::vector<std::string>& env = {});
  CliProcess(const CliProcess&) = delete;
  CliProcess& operator=(const CliProcess&) = delete;
  ~CliProcess();

  void send(int signal_number) const;
  /// True while the child has not exited (reaps it when it has).
  bool running();
  /// Wait for the child to end (killing it with SIGKILL after `timeout`) and collect its output.
  CliResult wait(std::chrono::milliseconds timeout = std::chrono::seconds(60));

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  int status_ = 0;
  std::filesystem::path out_file_, err_file_;
  std::string command_;
};

/// Run FORMBENCH_BINARY with `args` (and the extra environment `env`) to completion.
CliResult run_cli(const std::vector<std::string>& args, const std::filesystem::path& cwd = {},
                  const std::vector<std::string>& env = {});

/// A fresh, empty folder private to this test process: <tmp>/formbench-cli-<pid>/<name>.
std::filesystem::path scratch_dir(const std::string& name);

/// The source tree and the test inputs under it.
std::filesystem::path source_dir();

/// The whole content of a file ("" when it cannot be read).
std::string slurp(const std::filesystem::path& file);

/// Every regular file under `folder` (relative path -> content), for before/after comparisons.
std::vector<std::pair<std::string, std::string>> snapshot(const std::filesystem::path& folder);

/// The *.json files directly in `dir` (file name -> content): records, cache entries.
std::map<std::string, std::string> json_files(const std::filesystem::path& dir);

/// Number of finished run records (runs/*.json, temp files excluded) in an output folder.
int finished_records(const std::filesystem::path& output_folder);

/// Whole or absent: checks (Catch2) that every record of runs/ parses and is finished ok;
/// returns how many there are.
int check_records_ok(const std::filesystem::path& output_folder);

/// Files a write left half-done (*.tmp.*) anywhere under `dir`.
int temp_files_under(const std::filesystem::path& dir);

/// `args` followed by "--set S" for each S of `sets`.
std::vector<std::string> with_sets(std::vector<std::string> args, const std::vector<std::string>& sets);

/// configs/smoke.yaml of the source tree.
std::string smoke_config();

/// The arguments of a small smoke run (20 steps, 1 trial, 2 jobs, quiet) into `out`, with `sets`.
std::vector<std::string> small_smoke_run_args(const std::filesystem::path& out,
                                              const std::vector<std::string>& sets);

/// "cmd: ...\nexit: ...\nstderr: ..." for INFO() when a check fails.
std::string describe(const CliResult& r);

}  // namespace formbench::cli_test
