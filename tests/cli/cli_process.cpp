#include "cli_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <thread>

#include "scratch_folder.hpp"

namespace formbench::cli_test {
namespace fs = std::filesystem;

namespace {
std::atomic<unsigned> g_capture_counter{0};

std::string join(const std::vector<std::string>& args) {
  std::string s = FORMBENCH_BINARY;
  for (const auto& a : args) s += " " + a;
  return s;
}
}  // namespace

CliProcess::CliProcess(const std::vector<std::string>& args, const fs::path& capture_dir,
                       const fs::path& cwd, const std::vector<std::string>& env)
    : command_(join(args)) {
  fs::create_directories(capture_dir);
  const unsigned n = g_capture_counter.fetch_add(1);
  out_file_ = capture_dir / ("stdout." + std::to_string(n));
  err_file_ = capture_dir / ("stderr." + std::to_string(n));
  // Build argv before fork: the child only calls async-signal-safe functions.
  std::vector<std::string> storage{FORMBENCH_BINARY};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : storage) argv.push_back(s.data());
  argv.push_back(nullptr);
  // `env` replaces the test's variables of the same names (getenv finds the first entry).
  std::vector<std::string> env_storage(env.begin(), env.end());
  auto overridden = [&](const std::string& entry) {
    const std::string name = entry.substr(0, entry.find('=') + 1);
    return std::any_of(env.begin(), env.end(), [&](const std::string& e) { return e.rfind(name, 0) == 0; });
  };
  for (char** e = environ; *e != nullptr; ++e)
    if (!overridden(*e)) env_storage.emplace_back(*e);
  std::vector<char*> envp;
  for (auto& s : env_storage) envp.push_back(s.data());
  envp.push_back(nullptr);
  const std::string out = out_file_.string(), err = err_file_.string(), dir = cwd.string();
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in = ::open("/dev/null", O_RDONLY);
    if (o < 0 || e < 0 || in < 0) ::_exit(125);
    ::dup2(in, 0);
    ::dup2(o, 1);
    ::dup2(e, 2);
    if (!dir.empty() && ::chdir(dir.c_str()) != 0) ::_exit(126);
    // The test runner may have SIGINT ignored or blocked; the CLI must see the default set-up.
    ::signal(SIGINT, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::execve(argv[0], argv.data(), envp.data());
    ::_exit(127);
  }
}

CliProcess::~CliProcess() {
  if (pid_ > 0 && !reaped_) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, &status_, 0);
  }
}

void CliProcess::send(int signal_number) const {
  if (pid_ > 0 && !reaped_) ::kill(pid_, signal_number);
}

bool CliProcess::running() {
  if (reaped_) return false;
  const pid_t r = ::waitpid(pid_, &status_, WNOHANG);
  if (r == pid_) reaped_ = true;
  return !reaped_;
}

CliResult CliProcess::wait(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (running()) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, &status_, 0);
      reaped_ = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  CliResult r;
  r.command = command_;
  if (WIFEXITED(status_)) r.exit_code = WEXITSTATUS(status_);
  if (WIFSIGNALED(status_)) r.signal = WTERMSIG(status_);
  r.out = slurp(out_file_);
  r.err = slurp(err_file_);
  return r;
}

CliResult run_cli(const std::vector<std::string>& args, const fs::path& cwd, const std::vector<std::string>& env) {
  static const fs::path capture = scratch_dir("_captures");
  CliProcess p(args, capture, cwd, env);
  return p.wait();
}

fs::path scratch_dir(const std::string& name) { return scratch_folder("cli", name); }

fs::path source_dir() { return FORMBENCH_SOURCE_DIR; }

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::vector<std::pair<std::string, std::string>> snapshot(const fs::path& folder) {
  std::vector<std::pair<std::string, std::string>> files;
  if (!fs::exists(folder)) return files;
  for (const auto& e : fs::recursive_directory_iterator(folder))
    if (e.is_regular_file()) files.push_back({fs::relative(e.path(), folder).string(), slurp(e.path())});
  std::sort(files.begin(), files.end());
  return files;
}

std::map<std::string, std::string> json_files(const fs::path& dir) {
  std::map<std::string, std::string> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".json") files[e.path().filename().string()] = slurp(e.path());
  return files;
}

int finished_records(const fs::path& output_folder) {
  std::error_code ec;
  int n = 0;
  for (const auto& e : fs::directory_iterator(output_folder / "runs", ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() > 5 && name.compare(name.size() - 5, 5, ".json") == 0) ++n;
  }
  return n;
}

int check_records_ok(const fs::path& output_folder) {
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(output_folder / "runs", ec)) {
    if (e.path().extension() != ".json") continue;
    INFO(e.path().string());
    nlohmann::json rec;
    CHECK_NOTHROW(rec = nlohmann::json::parse(slurp(e.path())));
    CHECK(rec.value("status", "") == "ok");
    ++n;
  }
  return n;
}

int temp_files_under(const fs::path& dir) {
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) ++n;
  return n;
}

std::vector<std::string> with_sets(std::vector<std::string> args, const std::vector<std::string>& sets) {
  for (const auto& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  return args;
}

std::string smoke_config() { return (source_dir() / "configs/smoke.yaml").string(); }

std::vector<std::string> small_smoke_run_args(const std::filesystem::path& out,
                                              const std::vector<std::string>& sets) {
  return with_sets({"run", smoke_config(), "-q", "-j", "2", "--set", "steps=20", "--set", "trials=1",
                    "--out", out.string()},
                   sets);
}

std::string describe(const CliResult& r) {
  std::ostringstream os;
  os << "command: " << r.command << "\nexit code: " << r.exit_code << ", signal: " << r.signal
     << "\nstderr: " << r.err << "\nstdout (first 400 chars): " << r.out.substr(0, 400);
  return os.str();
}

}  // namespace formbench::cli_test
