#pragma once
// Replay: one run of an output folder rebuilt from the folder's manifest.json alone (the resolved
// scenes, methods and trial settings, the steps and the run's seed), run again and checked
// against its record runs/<id>.json bit for bit (`formbench trial --from DIR --run ID`).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "formbench/experiment/experiment_config.hpp"
#include "formbench/experiment/manifest.hpp"

namespace formbench {

/// The experiment a manifest records, rebuilt without reading any config or scene file: its
/// `config` section parsed again as the files were (the same field lists). `manifest_file` names
/// it in errors. Throws InputError when a field is missing or malformed, or when the config no
/// longer matches the manifest's config_digest (an edited manifest).
Experiment experiment_from_manifest(const Manifest& manifest, const std::string& manifest_file);

/// A field of a replayed run that differs from its record; values as the JSON writes them.
struct ReplayDifference {
  std::string field;     ///< "status", "reason" or "means.<true cost>"
  std::string recorded;  ///< the record's value ("(absent)" when the record lacks it)
  std::string replayed;  ///< the replay's value ("(absent)" when the replay has none)
};

struct ReplayResult {
  std::string run_id;
  int means_compared = 0;                    ///< true costs whose means were compared
  bool recorded_ok = true;                   ///< the record's status
  std::vector<ReplayDifference> differences; ///< empty: every compared field is bit-identical
  bool equal() const { return differences.empty(); }
};

/// Replay run `run_id` of output folder `folder`, writing its trace to `trace_csv` when not empty.
/// Means are compared as IEEE doubles, bit for bit. Throws InputError for a missing folder, a
/// folder without a manifest, an unknown run id (naming a few that exist) or a run without a
/// finished record of the folder's config.
ReplayResult replay_run(const std::filesystem::path& folder, const std::string& run_id,
                        const std::string& trace_csv = "");

}  // namespace formbench
