#include "formbench/experiment/output_folder.hpp"

#include <unistd.h>

#include <chrono>
#include <ctime>
#include <optional>
#include <set>

#include "formbench/core/atomic_file.hpp"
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

std::optional<nlohmann::json> read_json(const fs::path& p) {
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) return std::nullopt;
  try {
    return nlohmann::json::parse(read_file(p));
  } catch (const std::exception&) {
    return std::nullopt;  // never trust a file we cannot parse: the run is redone
  }
}

/// The record of run `id` in `folder` when it is whole and finished for this config: it parses,
/// carries the config digest and its own id, and, when ok, a numeric mean for every true cost the
/// tables read from it. Anything else counts as not done: the run is redone, never trusted.
std::optional<nlohmann::json> finished_record(const fs::path& folder, const std::string& id,
                                              const std::string& digest,
                                              const std::vector<std::string>& true_costs) {
  auto rec = read_json(folder / "runs" / (id + ".json"));
  if (!rec || !rec->is_object()) return std::nullopt;
  try {
    if (rec->value("config_digest", std::string()) != digest) return std::nullopt;
    const RunOutcome o = run_outcome_from_json(*rec);
    if (o.id != id) return std::nullopt;
    if (o.ok) {
      if (!o.means.is_object()) return std::nullopt;
      for (const std::string& c : true_costs)
        if ((o.true_cost == kAllTrueCosts || o.true_cost == c) && !(o.means.contains(c) && o.means[c].is_number()))
          return std::nullopt;
    }
  } catch (const std::exception&) {
    return std::nullopt;
  }
  return rec;
}

std::vector<std::string> names_of(const nlohmann::json& list) {
  return list.get<std::vector<std::string>>();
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

/// Whether run `index` of the experiment's run list belongs to `shard`.
bool in_shard(std::size_t index, const ShardSelection& shard) {
  return static_cast<int>(index % static_cast<std::size_t>(shard.count)) == shard.index;
}

}  // namespace

nlohmann::json make_manifest(const Experiment& e, const std::vector<RunSpec>& runs,
                             const ShardSelection& shard) {
  nlohmann::json run_list = nlohmann::json::array();
  for (const RunSpec& r : runs) run_list.push_back(to_json(r));
  std::vector<std::string> env_names, method_names;
  for (const auto& s : e.environments) env_names.push_back(s.name);
  for (const auto& m : e.methods) method_names.push_back(m.name);
  return {{"schema", "formbench.manifest/1"},
          {"tool", {{"name", "formbench"}, {"version", formbench_version()}, {"commit", formbench_git_commit()}}},
          {"host", this_host()},
          {"start_time", utc_now()},
          {"experiment", e.name},
          {"source_file", e.source_file},
          {"config_digest", e.digest},
          {"shard", {{"index", shard.index}, {"count", shard.count}}},
          {"true_costs", e.true_costs},
          {"environments", env_names},
          {"methods", method_names},
          {"config", e.resolved},
          {"runs", run_list}};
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
/// times; the ids of the others go to `missing`.
FolderRuns collect_outcomes(const fs::path& folder, const nlohmann::json& manifest,
                            std::vector<std::string>* missing) {
  FolderRuns out;
  out.true_costs = names_of(manifest.at("true_costs"));
  out.environments = names_of(manifest.at("environments"));
  out.methods = names_of(manifest.at("methods"));
  const std::string digest = manifest.at("config_digest");
  out.config_digest = digest;
  out.steps = manifest.at("config").at("experiment").at("steps").get<int>();
  // Run ids are safe file names: read_manifest checked a manifest read from disk, and one made
  // by make_manifest holds ids of validated names.
  for (const auto& r : manifest.at("runs")) {
    const std::string id = r.at("id");
    auto rec = finished_record(folder, id, digest, out.true_costs);
    if (!rec) {
      if (missing) missing->push_back(id);
      continue;
    }
    out.runs.push_back(run_outcome_from_json(*rec));
    std::optional<double> wall;
    if (auto timing = read_json(folder / "timing" / (id + ".json"));
        timing && timing->is_object() && timing->contains("wall_s") && (*timing)["wall_s"].is_number())
      wall = (*timing)["wall_s"].get<double>();
    out.wall_s.push_back(wall);
  }
  return out;
}

}  // namespace

nlohmann::json read_manifest(const fs::path& folder) {
  const fs::path p = folder / "manifest.json";
  auto m = read_json(p);
  if (!m) throw InputError({p.string()}, "", "missing or unreadable manifest: not a formbench output folder");
  for (const char* key : {"config_digest", "runs", "true_costs", "environments", "methods"})
    if (!m->contains(key)) throw InputError({p.string()}, key, "missing in manifest");
  try {
    // The trials' steps set the zero rule's resolution (relative_rule.hpp).
    const nlohmann::json* steps = nullptr;
    if ((*m).contains("config") && (*m)["config"].is_object() && (*m)["config"].contains("experiment") &&
        (*m)["config"]["experiment"].is_object() && (*m)["config"]["experiment"].contains("steps"))
      steps = &(*m)["config"]["experiment"]["steps"];
    if (!steps || !steps->is_number_integer() || steps->get<long long>() < 1)
      throw InputError({p.string()}, "config.experiment.steps", "missing in manifest, or not a positive integer");
    (void)m->at("config_digest").get<std::string>();
    for (const char* key : {"true_costs", "environments", "methods"}) (void)names_of(m->at(key));
    if (!m->at("runs").is_array()) throw InputError({p.string()}, "runs", "must be a list");
    // Run ids become file names: one with '/' or '..' must not reach a path.
    for (const auto& r : m->at("runs")) {
      const std::string id = r.at("id").get<std::string>();
      if (!is_safe_file_component(id)) throw InputError({p.string()}, "runs", "unsafe run id '" + id + "'");
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError({p.string()}, "", std::string("malformed manifest: ") + e.what());
  }
  return *m;
}

RunExperimentResult run_experiment(const Experiment& e, const RunFunction& run,
                                   const RunExperimentOptions& o) {
  RunExperimentResult result;
  result.output = o.output ? *o.output : e.output;
  const fs::path& out = result.output;
  const std::vector<RunSpec> all_runs = enumerate_runs(e);

  // One writer per folder: the lock comes before the config check so that a second run (even with
  // --force) never replaces the files of a first one still writing.
  ensure_writable_folder(out);
  FolderLock lock(out, o.lock);
  // Refuse to mix configs in one folder (checked before anything else is written).
  if (auto old = read_json(out / "manifest.json")) {
    const bool readable = old->is_object() && old->contains("config_digest") && (*old)["config_digest"].is_string();
    const std::string old_digest = readable ? (*old)["config_digest"].get<std::string>() : "unreadable";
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
  const nlohmann::json manifest = make_manifest(e, all_runs, o.shard);
  write_file_atomically(out / "manifest.json", manifest.dump(1) + "\n");

  std::vector<bool> done(mine.size(), false);
  for (std::size_t i = 0; i < mine.size(); ++i) {
    done[i] = finished_record(out, mine[i].id, e.digest, e.true_costs).has_value();
  }
  RunFunction stamped = [&](const RunSpec& spec) {
    nlohmann::json r = run(spec);
    r["config_digest"] = e.digest;
    return r;
  };
  BatchOptions bo;
  bo.jobs = o.jobs;
  bo.progress = o.progress;
  bo.stop = o.stop;
  result.batch = run_batch(mine, done, [&](const RunSpec& spec) {
    try {
      return stamped(spec);
    } catch (const std::exception& ex) {
      nlohmann::json f = failed_record(spec, ex.what());
      f["config_digest"] = e.digest;
      return f;
    }
  }, out, bo);

  std::vector<std::string> missing;
  const FolderRuns outcomes = collect_outcomes(out, manifest, &missing);
  for (const auto& r : outcomes.runs) result.failed_runs += r.ok ? 0 : 1;
  result.complete = missing.empty();
  if (result.complete) {
    result.tables = build_tables(outcomes);
    write_tables(out, *result.tables, outcomes);
  }
  return result;
}

FolderRuns read_folder_runs(const fs::path& folder) {
  const nlohmann::json manifest = read_manifest(folder);
  std::vector<std::string> missing;
  FolderRuns runs = collect_outcomes(folder, manifest, &missing);
  if (!missing.empty())
    throw InputError({folder.string()}, "runs",
                     std::to_string(missing.size()) + " run(s) have no finished record, e.g. " +
                         missing.front() + " (resume with formbench run, or merge the other shards)");
  return runs;
}

Tables tables_from_folder(const fs::path& folder) { return build_tables(read_folder_runs(folder)); }

Tables merge_folders(const std::vector<fs::path>& shards, const fs::path& output,
                     const FolderLockOptions& lock_options) {
  if (shards.empty()) throw InputError({}, "merge", "no shard folders given");
  std::vector<nlohmann::json> manifests;
  for (const auto& s : shards) manifests.push_back(read_manifest(s));
  const std::string digest = manifests.front().at("config_digest");
  for (std::size_t i = 1; i < shards.size(); ++i)
    if (manifests[i].at("config_digest") != digest)
      throw InputError({(shards[i] / "manifest.json").string()}, "config_digest",
                       "comes from a different config than " + shards.front().string() + " (" +
                           manifests[i].at("config_digest").get<std::string>() + " vs " + digest + ")");
  // Find each run's record in whichever shard has it; every run must be somewhere.
  nlohmann::json merged = manifests.front();
  std::vector<std::pair<fs::path, std::string>> sources;  // (shard, id)
  const std::vector<std::string> true_costs = names_of(merged.at("true_costs"));
  for (const auto& r : merged.at("runs")) {
    const std::string id = r.at("id");
    bool found = false;
    for (const auto& s : shards) {
      if (finished_record(s, id, digest, true_costs)) {
        sources.push_back({s, id});
        found = true;
        break;
      }
    }
    if (!found) throw InputError({}, "merge", "run " + id + " is in none of the shard folders");
  }
  ensure_writable_folder(output, {"runs", "timing"});
  FolderLock lock(output, lock_options);
  for (const auto& [s, id] : sources) {
    write_file_atomically(output / "runs" / (id + ".json"), read_file(s / "runs" / (id + ".json")));
    if (fs::exists(s / "timing" / (id + ".json")))
      write_file_atomically(output / "timing" / (id + ".json"), read_file(s / "timing" / (id + ".json")));
  }
  merged["shard"] = {{"index", 0}, {"count", 1}};
  nlohmann::json from = nlohmann::json::array();
  for (const auto& s : shards) from.push_back(s.string());
  merged["merged_from"] = from;
  write_file_atomically(output / "manifest.json", merged.dump(1) + "\n");
  const FolderRuns runs = read_folder_runs(output);
  Tables t = build_tables(runs);
  write_tables(output, t, runs);
  return t;
}

RunPlan plan_run(const Experiment& e, const RunExperimentOptions& o) {
  RunPlan plan;
  plan.output = o.output ? *o.output : e.output;
  const std::vector<RunSpec> all_runs = enumerate_runs(e);
  plan.total = static_cast<int>(all_runs.size());
  plan.shard_sizes.assign(static_cast<std::size_t>(o.shard.count), 0);
  std::error_code ec;
  plan.folder_exists = fs::is_directory(plan.output, ec);
  plan.not_a_folder = !plan.folder_exists && fs::exists(plan.output, ec);
  if (plan.folder_exists) {
    if (auto m = read_json(plan.output / "manifest.json"))
      plan.folder_digest = m->is_object() && m->contains("config_digest") && (*m)["config_digest"].is_string()
                               ? (*m)["config_digest"].get<std::string>()
                               : "unreadable";
    plan.busy = live_lock_holder(plan.output);
  }
  for (std::size_t i = 0; i < all_runs.size(); ++i) {
    const bool done = plan.folder_exists && finished_record(plan.output, all_runs[i].id, e.digest, e.true_costs);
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
