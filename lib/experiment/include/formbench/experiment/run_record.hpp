#pragma once
// RunSpec: one unique run of an experiment (environment x method x observed true cost x trial).
// RunRecord: what the run produced, stored as runs/<id>.json; RunTiming: its wall time, stored
// apart as timing/<id>.json (so records stay byte-identical whatever the machine's speed). Each
// has one field list that writes the file and reads it back (schemas in docs/results.md).
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "formbench/core/fields.hpp"
#include "formbench/core/schema_version.hpp"
#include "formbench/experiment/cost_selector.hpp"
#include "formbench/methods/formation_method.hpp"
#include "formbench/methods/trial_result.hpp"

namespace formbench {

/// A run's true cost (a CostSelector) as a field of its file: its run_word(), "all" for every().
template <class Archive>
void run_true_cost_field(Archive& a, const char* key, CostSelector& v) {
  std::string word = v.run_word();
  a.required_field(key, word);
  v = CostSelector::from_run_word(word);
}

struct RunSpec {
  std::string id;           ///< "<env>__<method>__<true cost or all>__t<k>", a safe file name
  int environment = 0;      ///< index into the experiment's environments
  int method = 0;           ///< index into the experiment's methods
  std::string environment_name;
  std::string method_name;
  /// The observed true cost, or every(): a method that observes none, scored on every true cost.
  CostSelector true_cost;
  int trial = 0;
  std::uint64_t seed = 0;   ///< derive_seed(master, {environment, method, true_cost.run_word(), trial})
  /// The manifest's entry of the run (the indices are not stored: they follow from the names).
  template <class Archive>
  void serialize(Archive& a) {
    a.required_field("id", id);
    a.required_field("environment", environment_name);
    a.required_field("method", method_name);
    run_true_cost_field(a, "true_cost", true_cost);
    a.required_field("trial", trial);
    a.required_field("seed", seed);
  }
  void validate() const;  ///< a safe file name as id; throws std::invalid_argument
};

/// The Robotarium's safety counters of a run (SafetyCounts, formbench/sim/safety_monitor.hpp).
struct RunSafety {
  long boundary = 0, collision = 0, actuator = 0;
  template <class Archive>
  void serialize(Archive& a) {
    a.field("boundary", boundary);
    a.field("collision", collision);
    a.field("actuator", actuator);
  }
  bool operator==(const RunSafety&) const = default;
};

struct LeaderProgress {
  int waypoint = 0;  ///< the waypoint index the leader drives to at the end
  int laps = 0;      ///< completed laps of the waypoint loop
  template <class Archive>
  void serialize(Archive& a) {
    a.field("waypoint", waypoint);
    a.field("laps", laps);
  }
  bool operator==(const LeaderProgress&) const = default;
};

inline constexpr SchemaVersion kRunRecordSchema{"formbench.run", 1, 0};

struct RunRecord {
  // The run (RunSpec's stored fields) and the config that made it.
  std::string id, environment, method;
  CostSelector true_cost;  ///< RunSpec::true_cost
  int trial = 0;
  std::uint64_t seed = 0;
  std::string config_digest;  ///< "" until the output folder stamps it (run cache entries have none)
  RunStatus status = RunStatus::kOk;
  std::string reason;  ///< why it failed ("" when ok)
  int steps = 0;
  // Written for an ok run only.
  std::map<std::string, double> means;  ///< true cost name -> mean over steps (every registered one)
  long obstacle_crossings = 0;          ///< agent-obstacle pairs below the distance floor, over steps
  RunSafety safety;
  LeaderProgress leader;
  std::vector<std::array<double, 3>> final_poses;  ///< [x, y, theta] per robot, leader first
  /// The method kind's own statistics (MethodSummary::to_json; docs/results.md lists them per
  /// kind). Typed while the run is made; a record read back holds them as stored.
  std::shared_ptr<const MethodSummary> method_summary;

  bool ok() const { return status == RunStatus::kOk; }
  /// The mean of `cost`, or nullopt when the run failed or has none.
  std::optional<double> mean(const std::string& cost) const;
  /// The safety counters the tables average, by name: the Robotarium's and obstacle_crossings
  /// (none for a failed run).
  std::map<std::string, double> safety_counters() const;
  /// Throws std::invalid_argument (an empty id or names, a failed run without a reason).
  void validate() const;

  template <class Archive>
  void serialize(Archive& a) {
    a.schema(kRunRecordSchema);
    a.required_field("id", id);
    a.required_field("environment", environment);
    a.required_field("method", method);
    run_true_cost_field(a, "true_cost", true_cost);
    a.required_field("trial", trial);
    a.field("seed", seed);
    a.field("config_digest", config_digest);
    a.required_field("status", status);
    a.field("reason", reason);
    a.field("steps", steps);
    if (!ok()) return;
    a.required_field("means", means);
    a.field("obstacle_crossings", obstacle_crossings);
    a.field("safety", safety);
    a.field("leader", leader);
    a.field("final_poses", final_poses);
    a.field("method_summary", method_summary);
  }
};

/// The record of `spec` from its trial's result (no config digest yet).
RunRecord make_run_record(const RunSpec& spec, const TrialResult& result);
/// `record` relabelled as run `spec` (a cached run reused by another experiment).
void set_run_identity(RunRecord& record, const RunSpec& spec);

/// The record as stored (a JSON object, without its checksum) and read back. Reading throws
/// InputError naming `file` for a malformed record or one of a newer major schema.
nlohmann::json to_json(const RunRecord& record);
RunRecord run_record_from_json(const nlohmann::json& stored, const std::string& file);

/// A method summary read back from a record: the stored object, unchanged.
void to_json(nlohmann::json& out, const std::shared_ptr<const MethodSummary>& summary);
void from_json(const nlohmann::json& in, std::shared_ptr<const MethodSummary>& summary);

inline constexpr SchemaVersion kRunTimingSchema{"formbench.timing", 1, 0};

/// timing/<id>.json: how long a run took on the machine that made it.
struct RunTiming {
  std::string id;
  double wall_s = 0.0;
  template <class Archive>
  void serialize(Archive& a) {
    a.schema(kRunTimingSchema);
    a.required_field("id", id);
    a.required_field("wall_s", wall_s);
  }
};
nlohmann::json to_json(const RunTiming& timing);
RunTiming run_timing_from_json(const nlohmann::json& stored, const std::string& file);

}  // namespace formbench
