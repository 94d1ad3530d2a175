#pragma once
// RunSpec: one unique run of an experiment (environment x method x observed true cost x trial).
// RunRecord: what the run produced, stored as runs/<id>.json (schema in docs/results.md).
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace formbench {

/// The label of runs whose method does not observe a true cost: scored on every true cost.
inline constexpr const char* kAllTrueCosts = "all";

struct RunSpec {
  std::string id;           ///< "<env>__<method>__<true cost or all>__t<k>", a safe file name
  int environment = 0;      ///< index into the experiment's environments
  int method = 0;           ///< index into the experiment's methods
  std::string environment_name;
  std::string method_name;
  std::string true_cost;    ///< observed true cost, or kAllTrueCosts
  int trial = 0;
  std::uint64_t seed = 0;   ///< derive_seed(master, {environment, method, true_cost, trial})
};

nlohmann::json to_json(const RunSpec& spec);

/// Run record fields read back by the aggregation (the rest of the record is kept verbatim).
struct RunOutcome {
  std::string id, environment, method, true_cost;
  int trial = 0;
  std::uint64_t seed = 0;
  bool ok = false;
  std::string reason;
  nlohmann::json means;  ///< true cost name -> mean over steps
  /// Robotarium safety counters of an ok run: every number of the record's `safety` object under
  /// its own name, and `obstacle_crossings` (docs/results.md).
  std::map<std::string, double> safety;
};

/// Parse the fields the tables need; throws std::runtime_error naming what is missing.
RunOutcome run_outcome_from_json(const nlohmann::json& record);

}  // namespace formbench
