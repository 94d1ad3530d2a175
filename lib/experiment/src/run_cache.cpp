#include "formbench/experiment/run_cache.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <system_error>

#include "formbench/core/atomic_file.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/core/output_error.hpp"
#include "formbench/experiment/output_folder.hpp"
#include "formbench/methods/trial_result.hpp"

namespace formbench {
namespace fs = std::filesystem;

namespace {

/// The build's identity: the digest of the committed sources it was built from (so commits that
/// change no code keep the cache), and for a dirty tree the commit and the executable itself.
/// Empty when it cannot be told (no commit stamped, or an unreadable executable): such a build
/// never caches.
std::string build_identity() {
  std::string id = formbench_git_commit();
  if (id.empty() || id.find("unknown") != std::string::npos) return "";
  if (id.find("dirty") == std::string::npos) {
    const std::string code = formbench_code_digest();
    return code.empty() ? "" : formbench_version() + " code " + code;
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  const auto size = fs::file_size(exe, ec);
  if (ec) return "";
  const auto time = fs::last_write_time(exe, ec).time_since_epoch().count();
  if (ec) return "";
  return formbench_version() + " " + id + " " + exe.string() + " " + std::to_string(size) + " " +
         std::to_string(time);
}

}  // namespace

std::string run_input_digest(const Experiment& e, const RunSpec& spec) {
  nlohmann::json settings = e.resolved.at("experiment");
  // Experiment-level lists and names do not decide a run; the run's own entries are added below.
  for (const char* key : {"name", "trials", "output", "environments", "methods", "true_costs", "study_plan"})
    settings.erase(key);
  const nlohmann::json inputs = {
      {"scene", e.resolved.at("environments").at(static_cast<std::size_t>(spec.environment))},
      {"method", e.resolved.at("methods").at(static_cast<std::size_t>(spec.method)).at("config")},
      {"settings", settings},
      {"steps", e.steps},
      {"seed", spec.seed},
      {"true_cost", spec.true_cost},
      {"build", build_identity()},
  };
  return json_digest(inputs);
}

RunFunction cached_run_function(const Experiment& e, RunFunction run, const fs::path& cache_dir) {
  if (build_identity().empty())
    throw InputError({cache_dir.string()}, "--cache",
                     "this build cannot be told apart from others (no git commit stamped, or its "
                     "executable is unreadable), so its runs are not cached; build from a git "
                     "checkout or run without --cache");
  std::error_code ec;
  fs::create_directories(cache_dir, ec);
  if (ec) throw OutputError(cache_dir, "cannot create the run cache folder", ec.value());
  return [&e, run = std::move(run), cache_dir](const RunSpec& spec) {
    const fs::path file = cache_dir / (run_input_digest(e, spec) + ".json");
    if (std::ifstream in{file}) {
      std::stringstream text;
      text << in.rdbuf();
      nlohmann::json record = nlohmann::json::parse(text.str(), nullptr, false);
      if (record.is_object() && record.value("status", std::string()) == to_string(RunStatus::kOk)) {
        record.update(to_json(spec));  // this experiment's id, names and indices
        return record;
      }
    }
    nlohmann::json record = run(spec);
    if (record.value("status", std::string()) == to_string(RunStatus::kOk)) {
      try {
        write_file_atomically(file, record.dump() + "\n");
      } catch (const std::exception& error) {
        // A full or read-only cache must not turn a good run into a failed one.
        std::fprintf(stderr, "formbench: warning: run %s not cached: %s\n", spec.id.c_str(), error.what());
      }
    }
    return record;
  };
}

}  // namespace formbench
