#include "formbench/experiment/run_cache.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <optional>
#include <system_error>

#include "formbench/core/atomic_file.hpp"
#include "formbench/core/checksum.hpp"
#include "formbench/core/read_error.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/core/output_error.hpp"
#include "formbench/experiment/output_folder.hpp"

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
      // The scene's text, not its file's name: the same scene reached from another folder is the same run.
      {"scene", e.resolved.at("environments").at(static_cast<std::size_t>(spec.environment)).at("scene")},
      {"method", e.resolved.at("methods").at(static_cast<std::size_t>(spec.method)).at("config")},
      {"settings", settings},
      {"steps", e.steps},
      {"seed", spec.seed},
      {"true_cost", spec.true_cost.run_word()},
      {"build", build_identity()},
  };
  return json_digest(inputs);
}

namespace {

/// Move a damaged cache entry to `cache_dir`/corrupt/ (replacing an older copy of the same name),
/// unless another writer has replaced it meanwhile (then it is no longer the file that was read).
/// "" when moved, else why not.
std::string move_aside(const fs::path& cache_dir, const fs::path& entry, const struct stat& read_identity) {
  struct stat now {};
  if (::stat(entry.c_str(), &now) != 0) return errno == ENOENT ? "" : std::strerror(errno);
  if (now.st_dev != read_identity.st_dev || now.st_ino != read_identity.st_ino) return "";
  const fs::path aside = cache_dir / kCorruptFolder;
  std::error_code ec;
  fs::create_directories(aside, ec);
  if (ec) return aside.string() + ": " + ec.message();
  if (::rename(entry.c_str(), (aside / entry.filename()).c_str()) != 0 && errno != ENOENT)
    return std::strerror(errno);
  return "";
}

/// The cached record of `file` when it is whole, checked and ok; nullopt (with a warning for a
/// damaged or unreadable entry, which is moved aside) otherwise. Throws InputError for an entry a
/// newer formbench wrote (its digest would be another build's: a hand-copied file).
std::optional<RunRecord> cached_record(const fs::path& cache_dir, const fs::path& file, RunCacheStats* stats) {
  struct stat identity {};
  CheckedJson entry;
  try {
    if (::stat(file.c_str(), &identity) != 0) return std::nullopt;  // not cached (yet)
    entry = read_checked_json(file);
  } catch (const ReadError& error) {
    std::fprintf(stderr, "formbench: warning: cannot read the cache entry %s; running it\n", error.what());
    return std::nullopt;
  }
  if (entry.state == CheckedJson::State::kMissing) return std::nullopt;
  std::string problem = entry.state == CheckedJson::State::kUnchecked ? "carries no checksum" : entry.problem;
  if (entry.state == CheckedJson::State::kValid) {
    try {
      RunRecord record = run_record_from_json(entry.value, file.string());
      if (record.ok()) return record;
      problem = "is not an ok run record";
    } catch (const InputError& e) {
      if (e.field() == "schema") throw;
      problem = std::string("is not a run record (") + e.what() + ")";
    }
  }
  // Only ok records with a checksum are ever stored: anything else was damaged after it was written.
  if (stats) ++stats->damaged;
  const std::string not_moved = move_aside(cache_dir, file, identity);
  const std::string where = not_moved.empty() ? "moved to " + (cache_dir / kCorruptFolder / file.filename()).string()
                                              : "not moved aside (" + not_moved + ")";
  std::fprintf(stderr, "formbench: warning: the cache entry %s %s; %s, running it again\n", file.string().c_str(),
               problem.c_str(), where.c_str());
  return std::nullopt;
}

}  // namespace

RunFunction cached_run_function(const Experiment& e, RunFunction run, const fs::path& cache_dir,
                                RunCacheStats* stats) {
  if (build_identity().empty())
    throw InputError({cache_dir.string()}, "--cache",
                     "this build cannot be told apart from others (no git commit stamped, or its "
                     "executable is unreadable), so its runs are not cached; build from a git "
                     "checkout or run without --cache");
  std::error_code ec;
  fs::create_directories(cache_dir, ec);
  if (ec) throw OutputError(cache_dir, "cannot create the run cache folder", ec.value());
  return [&e, run = std::move(run), cache_dir, stats](const RunSpec& spec) {
    const fs::path file = cache_dir / (run_input_digest(e, spec) + ".json");
    if (std::optional<RunRecord> record = cached_record(cache_dir, file, stats)) {
      if (stats) ++stats->read;
      set_run_identity(*record, spec);  // this experiment's id and names
      return std::move(*record);
    }
    RunRecord record = run(spec);
    if (record.ok()) {
      try {
        write_file_atomically(file, with_checksum(to_json(record)).dump() + "\n");
        if (stats) ++stats->stored;
      } catch (const std::exception& error) {
        // A full or read-only cache must not turn a good run into a failed one.
        std::fprintf(stderr, "formbench: warning: run %s not cached: %s\n", spec.id.c_str(), error.what());
      }
    }
    return record;
  };
}

}  // namespace formbench
