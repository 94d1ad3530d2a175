#include "formbench/experiment/replay.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "formbench/core/checksum.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/core/output_error.hpp"
#include "formbench/core/yaml_reader.hpp"
#include "formbench/costs/true_costs.hpp"
#include "formbench/experiment/batch_runner.hpp"
#include "formbench/experiment/output_folder.hpp"
#include "formbench/experiment/trial_runner.hpp"
#include "formbench/scene/scene_io.hpp"

namespace formbench {
namespace fs = std::filesystem;
namespace {

const nlohmann::json& member(const nlohmann::json& object, const std::string& key, const std::string& file,
                             const std::string& path) {
  if (!object.is_object() || !object.contains(key))
    throw InputError({file}, path.empty() ? key : path + "." + key, "missing in manifest");
  return object.at(key);
}

/// A YAML document holding `text` (JSON is YAML's flow style: the manifest's resolved configs
/// parse as the files did; numbers keep every digit nlohmann wrote, strtod reads them back exactly).
YAML::Node yaml_document(const std::string& text, const std::string& file, const std::string& field) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError({file}, field, std::string("not valid YAML: ") + e.what());
  }
}

/// The run ids of `ids` sharing the longest prefix with `wanted`, at most `count`, in folder order.
std::string nearest_ids(const std::vector<std::string>& ids, const std::string& wanted, std::size_t count) {
  auto common = [&](const std::string& id) {
    std::size_t n = 0;
    while (n < id.size() && n < wanted.size() && id[n] == wanted[n]) ++n;
    return n;
  };
  std::vector<std::size_t> order(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return common(ids[a]) > common(ids[b]); });
  order.resize(std::min(count, order.size()));
  std::sort(order.begin(), order.end());
  std::string list;
  for (std::size_t i : order) list += (list.empty() ? "" : ", ") + ids[i];
  return list;
}

/// Two JSON values as the same bits: numbers as IEEE doubles (so -0.0 differs from 0.0), the rest
/// as written.
bool same_bits(const nlohmann::json& a, const nlohmann::json& b) {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    std::uint64_t bx = 0, by = 0;
    std::memcpy(&bx, &x, sizeof x);
    std::memcpy(&by, &y, sizeof y);
    return bx == by;
  }
  return a == b;
}

constexpr const char* kAbsent = "(absent)";

}  // namespace

Experiment experiment_from_manifest(const nlohmann::json& manifest, const std::string& file) {
  const nlohmann::json& config = member(manifest, "config", file, "");
  const nlohmann::json& digest = member(manifest, "config_digest", file, "");
  if (!digest.is_string()) throw InputError({file}, "config_digest", "must be a string");
  if (json_digest(config) != digest.get<std::string>())
    throw InputError({file}, "config",
                     "does not match config_digest " + digest.get<std::string>() + " (digest " +
                         json_digest(config) + "): the manifest was edited, its runs cannot be replayed");

  Experiment e;
  e.source_file = file;
  e.resolved = config;
  e.digest = digest.get<std::string>();
  {
    // The experiment's own keys, read as load_experiment reads them; finish() refuses a key this
    // formbench does not know (a newer tool's setting would otherwise be dropped silently).
    const nlohmann::json& x = member(config, "experiment", file, "config");
    YamlReader r(yaml_document(x.dump(), file, "config.experiment"), file, "config.experiment");
    e.name = r.string("name");
    e.seed = static_cast<std::uint64_t>(r.integer("seed", 0, (1LL << 62)));
    e.steps = static_cast<int>(r.integer("steps", 1, 10'000'000));
    e.trials = static_cast<int>(r.integer("trials", 1, 100'000));
    e.true_costs = r.strings("true_costs");
    const std::vector<std::string> known = true_cost_names();
    for (const std::string& c : e.true_costs)
      if (std::find(known.begin(), known.end(), c) == known.end())
        r.fail("true_costs", "unknown true cost '" + c + "'");
    (void)r.strings("environments");
    (void)r.strings("methods");
    e.output = r.string("output");
    e.study_plan = r.string("study_plan", "");  // as load_experiment reads it (issue 26: one field list)
    e.trial = parse_trial_settings(r);
    r.finish();
  }
  const nlohmann::json& scenes = member(config, "environments", file, "config");
  const nlohmann::json& methods = member(config, "methods", file, "config");
  if (!scenes.is_array() || !methods.is_array())
    throw InputError({file}, "config", "environments and methods must be lists");
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const std::string at = "config.environments[" + std::to_string(i) + "]";
    const nlohmann::json& text = member(scenes[i], "scene", file, at);
    if (!text.is_string()) throw InputError({file}, at + ".scene", "must be the scene's YAML text");
    e.environments.push_back(parse_scene(yaml_document(text.get<std::string>(), file, at + ".scene"),
                                         file + " (" + at + ".scene)"));
  }
  for (std::size_t i = 0; i < methods.size(); ++i) {
    const std::string at = "config.methods[" + std::to_string(i) + "]";
    const nlohmann::json& m = member(methods[i], "config", file, at);
    e.methods.push_back(parse_method_config(yaml_document(m.dump(), file, at + ".config"),
                                            file + " (" + at + ".config)"));
  }
  return e;
}

ReplayResult replay_run(const fs::path& folder, const std::string& run_id, const std::string& trace_csv) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw InputError({folder.string()}, "--from",
                     fs::exists(folder, ec) ? "is not a folder, expected a formbench output folder"
                                            : "no such folder");
  const nlohmann::json manifest = read_manifest(folder);
  const std::string manifest_file = (folder / "manifest.json").string();

  const nlohmann::json* entry = nullptr;
  std::vector<std::string> ids;
  for (const nlohmann::json& r : manifest.at("runs")) {
    ids.push_back(r.at("id").get<std::string>());
    if (ids.back() == run_id) entry = &r;
  }
  if (!entry)
    throw InputError({manifest_file}, "--run",
                     "no run '" + run_id + "' in this folder (" + std::to_string(ids.size()) +
                         " runs, e.g. " + nearest_ids(ids, run_id, 5) + ")");

  const Experiment e = experiment_from_manifest(manifest, manifest_file);
  RunSpec spec;
  try {
    spec.id = run_id;
    spec.environment_name = entry->at("environment").get<std::string>();
    spec.method_name = entry->at("method").get<std::string>();
    spec.true_cost = entry->at("true_cost").get<std::string>();
    spec.trial = entry->at("trial").get<int>();
    spec.seed = entry->at("seed").get<std::uint64_t>();
  } catch (const nlohmann::json::exception& ex) {
    throw InputError({manifest_file}, "runs", "malformed entry of run '" + run_id + "': " + ex.what());
  }
  auto index_of = [&](const auto& list, const std::string& name, const char* what) {
    for (std::size_t i = 0; i < list.size(); ++i)
      if (list[i].name == name) return static_cast<int>(i);
    throw InputError({manifest_file}, "runs", "run '" + run_id + "' names " + what + " '" + name +
                                                  "', which the manifest's config does not hold");
  };
  spec.environment = index_of(e.environments, spec.environment_name, "environment");
  spec.method = index_of(e.methods, spec.method_name, "method");

  const fs::path record_file = folder / "runs" / (run_id + ".json");
  if (!fs::is_regular_file(record_file, ec))
    throw InputError({record_file.string()}, "--run",
                     "run '" + run_id + "' has no record yet (finish it with formbench run)");
  const CheckedJson read = read_checked_json(record_file);
  if (read.state == CheckedJson::State::kMismatch)
    throw InputError({record_file.string()}, kChecksumField, "the run record " + read.problem);
  if (!read.usable())
    throw InputError({record_file.string()}, "", "unreadable run record: " + read.problem);
  const nlohmann::json& record = read.value;
  RunOutcome recorded;
  try {
    recorded = run_outcome_from_json(record);
  } catch (const std::exception& ex) {
    throw InputError({record_file.string()}, "", std::string("unreadable run record: ") + ex.what());
  }
  if (record.contains("means") && !record["means"].is_object())
    throw InputError({record_file.string()}, "means", "must be a map of true cost to mean");
  if (record.value("config_digest", std::string()) != e.digest)
    throw InputError({record_file.string()}, "config_digest",
                     "the record comes from another config than the manifest's (" + e.digest + ")");
  if (recorded.id != run_id)
    throw InputError({record_file.string()}, "id", "the record is of run '" + recorded.id + "'");

  // As run_experiment does: a run that throws gets a failed record.
  nlohmann::json replayed;
  try {
    replayed = run_one(e, spec, trace_csv);
  } catch (const InputError&) {
    throw;
  } catch (const OutputError&) {
    throw;
  } catch (const std::exception& ex) {
    replayed = failed_record(spec, ex.what());
  }

  ReplayResult result;
  result.run_id = run_id;
  result.recorded_ok = recorded.ok;
  auto text = [](const nlohmann::json* v) { return v ? v->dump() : std::string(kAbsent); };
  auto compare = [&](const std::string& field, const nlohmann::json* a, const nlohmann::json* b) {
    if (a && b && same_bits(*a, *b)) return;
    result.differences.push_back({field, text(a), text(b)});
  };
  auto find = [](const nlohmann::json& object, const std::string& key) -> const nlohmann::json* {
    return object.is_object() && object.contains(key) ? &object.at(key) : nullptr;
  };
  compare("status", find(record, "status"), find(replayed, "status"));
  if (!recorded.ok) compare("reason", find(record, "reason"), find(replayed, "reason"));
  const nlohmann::json none = nlohmann::json::object();
  const nlohmann::json* recorded_means = find(record, "means");
  const nlohmann::json* replayed_means = find(replayed, "means");
  const nlohmann::json& rm = recorded_means ? *recorded_means : none;
  const nlohmann::json& pm = replayed_means ? *replayed_means : none;
  for (const auto& [name, value] : rm.items()) {
    compare("means." + name, &value, find(pm, name));
    ++result.means_compared;
  }
  for (const auto& [name, value] : pm.items())
    if (!rm.contains(name)) compare("means." + name, nullptr, &value);
  return result;
}

}  // namespace formbench
