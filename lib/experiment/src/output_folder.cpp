#include "formbench/experiment/output_folder.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <optional>
#include <set>

#include "formbench/core/atomic_file.hpp"
#include "formbench/core/checksum.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/core/output_error.hpp"
#include "host_and_time.hpp"
#include "formbench/experiment/runs_table.hpp"

namespace formbench {
namespace fs = std::filesystem;

// formbench_version() and formbench_git_commit() live in the source cmake/write_build_stamp.cmake
// writes on every build, so that a new commit reaches manifests without reconfiguring.

ShardSelection parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  ShardSelection s;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    s.index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("trailing");
    const std::string n = text.substr(slash + 1);
    s.count = std::stoi(n, &used);
    if (used != n.size()) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw InputError({}, "--shard", "expected K/N with integers, got '" + text + "'");
  }
  if (s.count < 1 || s.index < 0 || s.index >= s.count)
    throw InputError({}, "--shard", "needs 0 <= K < N, got '" + text + "'");
  return s;
}

namespace {

/// The wall time of timing/<id>.json: nullopt when it is missing or damaged (it only blanks the
/// run's wall_s in runs.csv). Throws ReadError when it exists but cannot be read, InputError when
/// a newer formbench wrote it.
std::optional<double> read_wall_time(const fs::path& p) {
  std::optional<std::string> text = read_file_if_exists(p);
  if (!text) return std::nullopt;
  const nlohmann::json j = nlohmann::json::parse(*text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  try {
    return run_timing_from_json(j, p.string()).wall_s;
  } catch (const InputError& e) {
    if (e.field() == "schema") throw;
    return std::nullopt;
  }
}

/// The record file of one run, as resume, the tables and merge see it.
struct RecordFile {
  enum class State {
    kNotDone,   ///< absent, or whole but not a finished record of this config: the run is redone
    kDamaged,   ///< fails its checksum or does not parse: never used (docs/results.md, "Checksums")
    kFinished,  ///< whole, checked (or written before checksums), finished for this config
  };
  State state = State::kNotDone;
  fs::path file;
  CheckedJson read;    ///< the file as read and checked
  RunRecord record;    ///< kFinished: the record
};

/// The record of run `id` in `folder`: finished when its checksum holds (or it has none, being
/// older), it is a well-formed record carrying the config digest and its own id, and, when ok, a
/// mean for every true cost the tables read from it. Throws ReadError when the file exists but
/// cannot be read, InputError when a newer formbench wrote it.
RecordFile inspect_record(const fs::path& folder, const std::string& id, const std::string& digest,
                          const std::vector<std::string>& true_costs) {
  RecordFile r;
  r.file = folder / "runs" / (id + ".json");
  r.read = read_checked_json(r.file);
  if (r.read.damaged()) {
    r.state = RecordFile::State::kDamaged;
    return r;
  }
  if (!r.read.usable()) return r;
  try {
    r.record = run_record_from_json(r.read.value, r.file.string());
  } catch (const InputError& e) {
    if (e.field() == "schema") throw;  // a newer formbench's: never overwritten nor misread
    return r;
  }
  const RunRecord& rec = r.record;
  if (rec.config_digest != digest || rec.id != id) return r;
  if (rec.ok())
    for (const std::string& c : true_costs)
      if (rec.true_cost.selects(c) && !rec.mean(c)) return r;
  r.state = RecordFile::State::kFinished;
  return r;
}

/// The bad-input error of a damaged record (exit 2): the file, what is wrong, how to redo it.
InputError damaged_record_error(const RecordFile& r) {
  const bool checksum = r.read.state == CheckedJson::State::kMismatch;
  return InputError({r.file.string()}, checksum ? kChecksumField : "",
                    "the run record " + r.read.problem +
                        "; it is not used (formbench run on this folder runs it again)");
}

/// One note for the records of `folder` that carry no checksum (docs/results.md, "Checksums").
void note_unchecked_records(const fs::path& folder, int unchecked) {
  if (unchecked == 0) return;
  std::fprintf(stderr,
               "formbench: note: %s: %d run record(s) carry no checksum (written by a formbench older than "
               "checksums) and are read unchecked; run the experiment into a new folder to have every "
               "record checked\n",
               folder.string().c_str(), unchecked);
}

/// Create `dir` and `subfolders` in it; an output that cannot be written is an OutputError
/// (exit 4: the environment's fault, not the input's).
void ensure_writable_folder(const fs::path& dir, std::initializer_list<const char*> subfolders = {}) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) throw OutputError(dir, "exists and is not a folder");
  fs::create_directories(dir, ec);
  if (ec) throw OutputError(dir, "cannot create the output folder", ec.value());
  if (!fs::is_directory(dir)) throw OutputError(dir, "exists and is not a folder");
  if (::access(dir.c_str(), W_OK) != 0) throw OutputError(dir, "the output folder is not writable", errno);
  for (const char* sub : subfolders) {
    const fs::path p = dir / sub;
    if (fs::exists(p, ec) && !fs::is_directory(p, ec)) throw OutputError(p, "exists and is not a folder");
    fs::create_directories(p, ec);
    if (ec) throw OutputError(p, "cannot create folder", ec.value());
  }
}

/// Remove the temp files of write_file_atomically that a killed formbench left in `folder`, its
/// runs/ and its timing/ (never renamed, never read). Only while holding the folder's lock: no
/// other writer can have one in flight. The lock's own temp files are another process's business
/// (one may be taking the lock right now). Best effort: a file that cannot be removed stays.
void remove_leftover_temp_files(const fs::path& folder) {
  for (const fs::path& dir : {folder, folder / "runs", folder / "timing"}) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (name.find(".tmp.") == std::string::npos || name.rfind(FolderLock::kFileName, 0) == 0) continue;
      std::error_code ignored;
      if (entry.is_regular_file(ignored)) fs::remove(entry.path(), ignored);
    }
  }
}

/// Whether run `index` of the experiment's run list belongs to `shard`.
bool in_shard(std::size_t index, const ShardSelection& shard) {
  return static_cast<int>(index % static_cast<std::size_t>(shard.count)) == shard.index;
}

}  // namespace

Manifest make_manifest(const Experiment& e, const std::vector<RunSpec>& runs, const ShardSelection& shard,
                       const fs::path& folder) {
  Manifest m;
  m.tool = {"formbench", formbench_version(), formbench_git_commit()};
  m.host = this_host();
  m.start_time = utc_now();
  m.experiment = e.name;
  m.source_file = relative_to_folder(e.source_file, folder);
  m.config_digest = e.digest;
  m.shard = shard;
  m.true_costs = e.true_costs;
  for (const auto& s : e.environments) m.environments.push_back(s.name);
  for (const auto& method : e.methods) m.methods.push_back(method.name);
  m.config = e.resolved;
  m.runs = runs;
  return m;
}

void write_tables(const fs::path& folder, const Tables& t, const FolderRuns& runs) {
  write_file_atomically(folder / "tables.csv", tables_to_csv(t));
  write_file_atomically(folder / "tables.json", tables_to_json(t));
  write_file_atomically(folder / "tables.md", tables_to_markdown(t));
  write_file_atomically(folder / "runs.csv", runs_to_csv(runs.true_costs, runs.runs, runs.wall_s));
}

RelativeRule relative_rule_for(ZeroRule zero_rule, int steps) {
  const RelativeRule resolution = RelativeRule::resolution_of_steps(steps);
  return zero_rule == ZeroRule::kLowestPositive ? RelativeRule::lowest_positive(resolution.floor, resolution.basis)
                                                : resolution;
}

Tables build_tables(const FolderRuns& r, ZeroRule rule) {
  return build_tables(r.true_costs, r.environments, r.methods, r.runs, relative_rule_for(rule, r.steps));
}

Tables build_tables(const FolderRuns& r) { return build_tables(r, ZeroRule::kResolutionFloor); }

namespace {

/// The runs listed in `manifest` that have a whole record of the same digest, with their wall
/// times; the ids of the others go to `missing`. A damaged record is an InputError naming it.
FolderRuns collect_outcomes(const fs::path& folder, const Manifest& manifest, std::vector<std::string>* missing) {
  FolderRuns out;
  out.true_costs = manifest.true_costs;
  out.environments = manifest.environments;
  out.methods = manifest.methods;
  out.config_digest = manifest.config_digest;
  out.steps = manifest.steps();
  int unchecked = 0;
  // Run ids are safe file names: read_manifest checked a manifest read from disk, and one made
  // by make_manifest holds ids of validated names.
  for (const RunSpec& r : manifest.runs) {
    RecordFile rec = inspect_record(folder, r.id, manifest.config_digest, out.true_costs);
    if (rec.state == RecordFile::State::kDamaged) throw damaged_record_error(rec);
    if (rec.state != RecordFile::State::kFinished) {
      if (missing) missing->push_back(r.id);
      continue;
    }
    if (rec.read.state == CheckedJson::State::kUnchecked) ++unchecked;
    out.runs.push_back(std::move(rec.record));
    out.wall_s.push_back(read_wall_time(folder / "timing" / (r.id + ".json")));
  }
  note_unchecked_records(folder, unchecked);
  return out;
}

}  // namespace

Manifest read_manifest(const fs::path& folder) {
  const fs::path p = folder / "manifest.json";
  const CheckedJson read = read_checked_json(p);
  if (read.state == CheckedJson::State::kMismatch)
    throw InputError({p.string()}, kChecksumField,
                     "the manifest " + read.problem + "; it is not used (formbench run on this folder rewrites it)");
  if (!read.usable()) throw InputError({p.string()}, "", "missing or unreadable manifest: not a formbench output folder");
  if (read.state == CheckedJson::State::kUnchecked)
    std::fprintf(stderr, "formbench: note: %s carries no checksum (written by a formbench older than checksums) "
                         "and is read unchecked\n", p.string().c_str());
  Manifest m = manifest_from_json(read.value, p.string());
  // The trials' steps set the zero rule's resolution (relative_rule.hpp).
  if (m.steps() < 1)
    throw InputError({p.string()}, "config.experiment.steps", "missing in manifest, or not a positive integer");
  return m;
}

RunExperimentResult run_experiment(const Experiment& e, const RunFunction& run,
                                   const RunExperimentOptions& o) {
  RunExperimentResult result;
  result.output = o.output ? *o.output : e.output_folder;
  const fs::path& out = result.output;
  const std::vector<RunSpec> all_runs = enumerate_runs(e);

  // One writer per folder: the lock comes before the config check so that a second run (even with
  // --force) never replaces the files of a first one still writing.
  ensure_writable_folder(out);
  FolderLock lock(out, o.lock);
  remove_leftover_temp_files(out);
  // Refuse to mix configs in one folder (checked before anything else is written). The manifest
  // is rewritten from the config below, so one that fails its checksum but names this config's
  // digest only costs a warning: every record is checked on its own.
  if (const CheckedJson old = read_checked_json(out / "manifest.json"); old.state != CheckedJson::State::kMissing) {
    const bool readable = old.value.is_object() && old.value.contains("config_digest") && old.value["config_digest"].is_string();
    const std::string old_digest = readable ? old.value["config_digest"].get<std::string>() : "unreadable";
    if (old.damaged())
      std::fprintf(stderr, "formbench: warning: %s %s; it is rewritten from the config\n",
                   (out / "manifest.json").string().c_str(), old.problem.c_str());
    if (old_digest != e.digest) {
      if (!o.force)
        throw InputError({out.string()}, "output",
                         "holds results of a different config (digest " + old_digest + ", now " +
                             e.digest + "); use --force to replace them, or --out for another folder");
      std::error_code ec;
      for (const char* sub : {"runs", "timing"})
        if (fs::remove_all(out / sub, ec); ec) throw OutputError(out / sub, "cannot remove (--force)", ec.value());
      for (const char* f : {"manifest.json", "tables.csv", "tables.json", "tables.md", "runs.csv", "claims.json"})
        if (fs::remove(out / f, ec); ec) throw OutputError(out / f, "cannot remove (--force)", ec.value());
    }
  }
  ensure_writable_folder(out, {"runs", "timing"});

  std::vector<RunSpec> mine;
  for (std::size_t i = 0; i < all_runs.size(); ++i)
    if (in_shard(i, o.shard)) mine.push_back(all_runs[i]);
  // Resume: the finished records (a newer formbench's record stops here, before any write).
  std::vector<bool> done(mine.size(), false);
  for (std::size_t i = 0; i < mine.size(); ++i) {
    const RecordFile rec = inspect_record(out, mine[i].id, e.digest, e.true_costs);
    if (rec.state == RecordFile::State::kDamaged)
      std::fprintf(stderr, "formbench: warning: %s: the run record %s; running it again\n",
                   rec.file.string().c_str(), rec.read.problem.c_str());
    done[i] = rec.state == RecordFile::State::kFinished;
  }
  const Manifest manifest = make_manifest(e, all_runs, o.shard, out);
  write_file_atomically(out / "manifest.json", with_checksum(to_json(manifest)).dump(1) + "\n");
  const RunFunction stamped = [&](const RunSpec& spec) {
    RunRecord r = run(spec);
    r.config_digest = e.digest;
    return r;
  };
  BatchOptions bo;
  bo.jobs = o.jobs;
  bo.progress = o.progress;
  bo.stop = o.stop;
  result.batch = run_batch(mine, done, stamped, out, bo);

  std::vector<std::string> missing;
  const FolderRuns outcomes = collect_outcomes(out, manifest, &missing);
  for (const RunRecord& r : outcomes.runs) result.failed_runs += r.ok() ? 0 : 1;
  result.complete = missing.empty();
  if (result.complete) {
    result.tables = build_tables(outcomes);
    write_tables(out, *result.tables, outcomes);
  }
  return result;
}

FolderRuns read_folder_runs(const fs::path& folder) {
  const Manifest manifest = read_manifest(folder);
  std::vector<std::string> missing;
  FolderRuns runs = collect_outcomes(folder, manifest, &missing);
  if (!missing.empty())
    throw InputError({folder.string()}, "runs",
                     std::to_string(missing.size()) + " run(s) have no finished record, e.g. " +
                         (folder / "runs" / (missing.front() + ".json")).string() +
                         " (resume with formbench run, or merge the other shards)");
  return runs;
}

Tables tables_from_folder(const fs::path& folder) { return build_tables(read_folder_runs(folder)); }

Tables merge_folders(const std::vector<fs::path>& shards, const fs::path& output,
                     const FolderLockOptions& lock_options) {
  if (shards.empty()) throw InputError({}, "merge", "no shard folders given");
  std::vector<Manifest> manifests;
  for (const auto& s : shards) manifests.push_back(read_manifest(s));
  const std::string& digest = manifests.front().config_digest;
  for (std::size_t i = 1; i < shards.size(); ++i)
    if (manifests[i].config_digest != digest)
      throw InputError({(shards[i] / "manifest.json").string()}, "config_digest",
                       "comes from a different config than " + shards.front().string() + " (" +
                           manifests[i].config_digest + " vs " + digest + ")");
  // Find each run's record in whichever shard has it; every run must be somewhere. The bytes
  // checked are the bytes copied.
  Manifest merged = manifests.front();
  struct Source {
    fs::path shard;
    std::string id, text;
  };
  std::vector<Source> sources;
  for (const RunSpec& r : merged.runs) {
    bool found = false;
    for (const auto& s : shards) {
      const RecordFile rec = inspect_record(s, r.id, digest, merged.true_costs);
      if (rec.state == RecordFile::State::kDamaged) throw damaged_record_error(rec);
      if (rec.state == RecordFile::State::kFinished) {
        sources.push_back({s, r.id, rec.read.text});
        found = true;
        break;
      }
    }
    if (!found) throw InputError({}, "merge", "run " + r.id + " is in none of the shard folders");
  }
  ensure_writable_folder(output, {"runs", "timing"});
  FolderLock lock(output, lock_options);
  remove_leftover_temp_files(output);
  for (const Source& source : sources) {
    write_file_atomically(output / "runs" / (source.id + ".json"), source.text);
    if (auto timing = read_file_if_exists(source.shard / "timing" / (source.id + ".json")))
      write_file_atomically(output / "timing" / (source.id + ".json"), *timing);
  }
  // The first shard's manifest, as the one of a whole run: its paths relative to the new folder.
  const fs::path experiment_file = manifests.front().source_file.empty()
                                       ? fs::path()
                                       : fs::absolute(shards.front()) / manifests.front().source_file;
  merged.source_file = relative_to_folder(experiment_file, output);
  merged.shard = {0, 1};
  merged.merged_from.clear();
  for (const auto& s : shards) merged.merged_from.push_back(relative_to_folder(s, output));
  write_file_atomically(output / "manifest.json", with_checksum(to_json(merged)).dump(1) + "\n");
  const FolderRuns runs = read_folder_runs(output);
  Tables t = build_tables(runs);
  write_tables(output, t, runs);
  return t;
}

RunPlan plan_run(const Experiment& e, const RunExperimentOptions& o) {
  RunPlan plan;
  plan.output = o.output ? *o.output : e.output_folder;
  const std::vector<RunSpec> all_runs = enumerate_runs(e);
  plan.total = static_cast<int>(all_runs.size());
  plan.shard_sizes.assign(static_cast<std::size_t>(o.shard.count), 0);
  std::error_code ec;
  plan.folder_exists = fs::is_directory(plan.output, ec);
  plan.not_a_folder = !plan.folder_exists && fs::exists(plan.output, ec);
  if (plan.folder_exists) {
    if (const CheckedJson m = read_checked_json(plan.output / "manifest.json"); m.state != CheckedJson::State::kMissing)
      plan.folder_digest = m.value.is_object() && m.value.contains("config_digest") && m.value["config_digest"].is_string()
                               ? m.value["config_digest"].get<std::string>()
                               : "unreadable";
    plan.busy = live_lock_holder(plan.output);
  }
  for (std::size_t i = 0; i < all_runs.size(); ++i) {
    const bool done = plan.folder_exists && inspect_record(plan.output, all_runs[i].id, e.digest, e.true_costs).state ==
                                                RecordFile::State::kFinished;
    plan.done += done ? 1 : 0;
    ++plan.shard_sizes[i % plan.shard_sizes.size()];
    if (in_shard(i, o.shard)) {
      ++plan.shard_runs;
      plan.shard_done += done ? 1 : 0;
    }
  }
  return plan;
}

}  // namespace formbench
