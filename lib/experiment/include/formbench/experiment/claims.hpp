#pragma once
// Claims as code (issue 12 item 4): a claims file (configs/claims/paper.yaml; format and
// claims.json schema in docs/results.md) states claims about a result folder's tables; each is
// checked against a threshold, with a seeded bootstrap interval over trials and a mean-rank
// second opinion. `formbench claims RESULT_DIR [CLAIMS_FILE]` is the command.
#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "formbench/core/input_error.hpp"
#include "formbench/experiment/claim_kinds.hpp"
#include "formbench/experiment/tables.hpp"

namespace formbench {

struct BootstrapSettings {
  int resamples = 2000;
  std::uint64_t seed = 1;
  double level = 0.95;
};

/// When a claim holds: value >= threshold (at_least), > (above), <= (at_most), < (below).
enum class HoldsIf { kAtLeast, kAbove, kAtMost, kBelow };
const char* to_string(HoldsIf h);
bool holds(HoldsIf h, double value, double threshold);

struct Claim {
  std::string id, text;
  const ClaimKind* kind = nullptr;
  ClaimParameters parameters;
  double threshold = 0;
  HoldsIf holds_if = HoldsIf::kAtLeast;
  bool required = false;
};

struct ClaimsFile {
  std::string file;
  BootstrapSettings bootstrap;
  std::vector<Claim> claims;
};

/// Read a claims file and check every name it uses against the folder's (`tables`). Throws
/// InputError naming the file, line and field (malformed YAML, an unknown key or kind, a method,
/// environment or true cost the folder does not have, a repeated id).
ClaimsFile load_claims_file(const std::filesystem::path& file, const Tables& tables);

struct ClaimResult {
  Claim claim;                      ///< a copy: a report outlives the file it was checked from
  double value = 0;                 ///< on the folder's tables
  bool holds = false;               ///< the verdict
  double low = 0, high = 0;         ///< bootstrap percentile interval of the value
  int undefined_resamples = 0;      ///< resamples whose value was not finite (left out)
  bool confident = false;           ///< the whole interval gives the same verdict
  RankOpinion rank;                 ///< the mean-rank second opinion
  std::map<std::string, double> totals;  ///< T of every method the claim names
};

struct ClaimsReport {
  std::string folder, claims_file, config_digest;
  BootstrapSettings bootstrap;
  std::vector<ClaimResult> results;
  bool required_hold = true;        ///< every claim marked required holds
};

/// Check every claim on `tables` (built from `trials`, collect_cell_trials order) with the file's
/// bootstrap. Deterministic for the file's seed.
ClaimsReport check_claims(const ClaimsFile& file, const Tables& tables, const std::vector<CellTrials>& trials);

/// claims.json (schema formbench.claims/1, docs/results.md).
std::string claims_to_json(const ClaimsReport& report);
/// The readable table `formbench claims` prints.
std::string claims_to_text(const ClaimsReport& report);

}  // namespace formbench
