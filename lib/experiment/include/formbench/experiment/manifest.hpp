#pragma once
// Manifest: the manifest.json of an output folder (schema in docs/results.md): who made it, the
// resolved config and its digest, and the run list. One field list writes it and reads it back.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "formbench/core/fields.hpp"
#include "formbench/core/schema_version.hpp"
#include "formbench/experiment/run_record.hpp"

namespace formbench {

/// /1.1: source_file and merged_from relative to the folder (/1: as given), and config_digest
/// without the config's file paths (/1: of the whole config; config_digest_of).
inline constexpr SchemaVersion kManifestSchema{"formbench.manifest", 1, 1};

struct ShardSelection {
  int index = 0;  ///< 0-based
  int count = 1;
  template <class Archive>
  void serialize(Archive& a) {
    a.field("index", index);
    a.field("count", count);
  }
};

struct ToolIdentity {
  std::string name = "formbench";
  std::string version;  ///< formbench_version()
  std::string commit;   ///< formbench_git_commit()
  template <class Archive>
  void serialize(Archive& a) {
    a.field("name", name);
    a.field("version", version);
    a.field("commit", commit);
  }
};

struct Manifest {
  ToolIdentity tool;
  std::string host, start_time;  ///< of the command that wrote it
  std::string experiment;        ///< the experiment's name
  std::string source_file;       ///< the experiment file, relative to the folder
  std::string config_digest;     ///< config_digest_of(config)
  ShardSelection shard;
  std::vector<std::string> true_costs, environments, methods;  ///< names, in table order
  /// The resolved config as written (resolved_config, experiment_config.hpp): the stored form of
  /// the experiment, read back into one only by replay (experiment_from_manifest).
  nlohmann::json config;
  std::vector<RunSpec> runs;              ///< the whole experiment's, in order
  std::vector<std::string> merged_from;   ///< a merged folder's shard folders, relative to it

  /// config.experiment.steps: the trials' length, the zero rule's resolution.
  int steps() const;

  template <class Archive>
  void serialize(Archive& a) {
    a.schema(kManifestSchema);
    a.field("tool", tool);
    a.field("host", host);
    a.field("start_time", start_time);
    a.field("experiment", experiment);
    a.field("source_file", source_file);
    a.required_field("config_digest", config_digest);
    a.field("shard", shard);
    a.required_field("true_costs", true_costs);
    a.required_field("environments", environments);
    a.required_field("methods", methods);
    a.required_field("config", config);
    a.required_field("runs", runs);
    a.field("merged_from", merged_from);
  }
};

/// `path` as stored in a file of `folder`: relative to the folder, so the file reads the same in
/// every checkout (both made absolute first; lexical, symbolic links are not followed).
std::string relative_to_folder(const std::filesystem::path& path, const std::filesystem::path& folder);

nlohmann::json to_json(const Manifest& manifest);
/// Throws InputError naming `file`: a malformed manifest, or one of a newer major schema.
Manifest manifest_from_json(const nlohmann::json& stored, const std::string& file);

}  // namespace formbench
