#include "formbench/experiment/replay.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>
#include <optional>

#include "formbench/core/checksum.hpp"
#include "formbench/core/fields.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/core/join.hpp"
#include "formbench/core/yaml_reader.hpp"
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
  return join(order, ", ", [&](std::size_t i) { return ids[i]; });
}

/// Two doubles as the same bits (so -0.0 differs from 0.0).
bool same_bits(double x, double y) {
  std::uint64_t bx = 0, by = 0;
  std::memcpy(&bx, &x, sizeof x);
  std::memcpy(&by, &y, sizeof y);
  return bx == by;
}

constexpr const char* kAbsent = "(absent)";

}  // namespace

Experiment experiment_from_manifest(const Manifest& manifest, const std::string& file) {
  const nlohmann::json& config = manifest.config;
  // formbench.manifest/1 digested the whole config, /1.1 its content without file paths.
  const std::string digest = config_digest_of(config);
  if (digest != manifest.config_digest && json_digest(config) != manifest.config_digest)
    throw InputError({file}, "config",
                     "does not match config_digest " + manifest.config_digest + " (digest " + digest +
                         "): the manifest was edited, its runs cannot be replayed");

  Experiment e;
  {
    // The experiment's own keys, read by their field list as load_experiment reads them; an
    // unknown key is refused (a newer tool's setting would otherwise be dropped silently).
    const nlohmann::json& x = member(config, "experiment", file, "config");
    YamlReader r(yaml_document(x.dump(), file, "config.experiment"), file, "config.experiment");
    FieldReader::read_into(r, e);
  }
  e.source_file = file;
  e.resolved = config;
  e.digest = manifest.config_digest;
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
  const Manifest manifest = read_manifest(folder);
  const std::string manifest_file = (folder / "manifest.json").string();

  const RunSpec* entry = nullptr;
  std::vector<std::string> ids;
  for (const RunSpec& r : manifest.runs) {
    ids.push_back(r.id);
    if (r.id == run_id) entry = &r;
  }
  if (!entry)
    throw InputError({manifest_file}, "--run",
                     "no run '" + run_id + "' in this folder (" + std::to_string(ids.size()) +
                         " runs, e.g. " + nearest_ids(ids, run_id, 5) + ")");

  const Experiment e = experiment_from_manifest(manifest, manifest_file);
  RunSpec spec = *entry;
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
  const RunRecord recorded = run_record_from_json(read.value, record_file.string());
  if (recorded.config_digest != e.digest)
    throw InputError({record_file.string()}, "config_digest",
                     "the record comes from another config than the manifest's (" + e.digest + ")");
  if (recorded.id != run_id)
    throw InputError({record_file.string()}, "id", "the record is of run '" + recorded.id + "'");

  const RunRecord replayed = run_one(e, spec, trace_csv);

  ReplayResult result;
  result.run_id = run_id;
  result.recorded_ok = recorded.ok();
  auto compare = [&](const std::string& field, const std::optional<std::string>& a,
                     const std::optional<std::string>& b, bool same) {
    if (a && b && same) return;
    result.differences.push_back({field, a.value_or(kAbsent), b.value_or(kAbsent)});
  };
  auto quoted = [](const std::string& text) { return nlohmann::json(text).dump(); };  // as the record writes it
  compare("status", quoted(to_string(recorded.status)), quoted(to_string(replayed.status)),
          recorded.status == replayed.status);
  if (!recorded.ok()) compare("reason", quoted(recorded.reason), quoted(replayed.reason), recorded.reason == replayed.reason);
  const std::map<std::string, double> none;
  const std::map<std::string, double>& rm = recorded.ok() ? recorded.means : none;
  const std::map<std::string, double>& pm = replayed.ok() ? replayed.means : none;
  auto text = [](const std::map<std::string, double>& means, const std::string& name) -> std::optional<std::string> {
    const auto it = means.find(name);
    if (it == means.end()) return std::nullopt;
    return nlohmann::json(it->second).dump();  // the shortest text that reads back as the same double
  };
  for (const auto& [name, value] : rm) {
    const auto other = pm.find(name);
    compare("means." + name, text(rm, name), text(pm, name), other != pm.end() && same_bits(value, other->second));
    ++result.means_compared;
  }
  for (const auto& [name, value] : pm)
    if (!rm.count(name)) compare("means." + name, std::nullopt, text(pm, name), false);
  return result;
}

}  // namespace formbench
