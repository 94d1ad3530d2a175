#pragma once
// Claims as code (issue 12 item 4, issue 24 items 4-8): a claims file (configs/claims/paper.yaml;
// format and claims.json schema in docs/results.md) states claims about a result folder's tables.
// Each claim's value (claim_kinds.hpp) is checked against a one-sided threshold or a two-sided
// band, with a seeded two-level bootstrap interval (bootstrap.hpp: trials within environments,
// and environments then trials) and a second opinion, the environment vote: the same claim on
// each environment alone, which agrees when the claim holds in at least half of them. With a
// `paper_tables` file, the folder is also compared with the paper's tables row by row
// (paper_comparison.hpp). `formbench claims RESULT_DIR [CLAIMS_FILE]` is the command.
#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "formbench/core/fields.hpp"
#include "formbench/core/schema_version.hpp"
#include "formbench/experiment/bootstrap.hpp"
#include "formbench/experiment/claim_kinds.hpp"
#include "formbench/experiment/paper_comparison.hpp"
#include "formbench/experiment/tables.hpp"

namespace formbench {

/// A claims file's `bootstrap` section.
struct BootstrapSettings {
  int resamples = 2000;  ///< per level
  std::uint64_t seed = 1;
  double level = 0.95;   ///< of the central percentile interval
  void validate() const { check_fields(*this); }
  template <class Archive>
  void serialize(Archive& a) {
    a.field("resamples", resamples, ValueRange::between(1, 1'000'000));
    a.field("seed", seed, ValueRange::between(0, 0x1p62));
    a.field("level", level, ValueRange::above(0).below(1));
  }
};

/// When a claim holds: value >= t (at_least), > t (above), <= t (at_most), < t (below), or
/// low <= value <= high (within: a two-sided band).
enum class HoldsIf { kAtLeast, kAbove, kAtMost, kBelow, kWithin };
inline std::span<const EnumChoice<HoldsIf>> enum_choices(HoldsIf) {
  static constexpr EnumChoice<HoldsIf> kChoices[] = {{HoldsIf::kAtLeast, "at_least"},
                                                     {HoldsIf::kAbove, "above"},
                                                     {HoldsIf::kAtMost, "at_most"},
                                                     {HoldsIf::kBelow, "below"},
                                                     {HoldsIf::kWithin, "within"}};
  return kChoices;
}

struct HoldsRule {
  HoldsIf kind = HoldsIf::kAtLeast;
  double threshold = 0;      ///< one-sided kinds
  double low = 0, high = 0;  ///< within
  bool holds(double value) const;
  /// Whether every value in [lo, hi] gets `verdict` (false when an end is not finite).
  bool settled(double lo, double hi, bool verdict) const;
  /// ">= 0.65", "in [0.65, 0.85]" (digits < 0: the numbers as format_number writes them).
  std::string describe(int digits = 2) const;
  /// A claim's `holds_if` key, a field taking a map ({at_least: t} ... {within: [low, high]}) or
  /// the first version's word (`holds_if: at_least`) with a sibling `threshold`; required.
  void read_field(YamlReader& claim, const std::string& key);
  /// The map form.
  nlohmann::json write_field() const;
};

/// What part of a statement of the paper a claim checks: its direction (which method is lower)
/// or its magnitude (by how much).
enum class ClaimAspect { kDirection, kMagnitude };
inline std::span<const EnumChoice<ClaimAspect>> enum_choices(ClaimAspect) {
  static constexpr EnumChoice<ClaimAspect> kChoices[] = {{ClaimAspect::kDirection, "direction"},
                                                         {ClaimAspect::kMagnitude, "magnitude"}};
  return kChoices;
}

/// One element of a claims file's `claims` list.
struct Claim {
  std::string id, text;
  std::optional<ClaimAspect> aspect;
  ClaimKindRef kind;
  ClaimParameterFields fields;  ///< `parameters` as the file gives them (the kind's form)
  ClaimParameters parameters;   ///< `fields` resolved against the folder (load_claims_file)
  HoldsRule rule;               ///< `holds_if` (and `threshold`)
  bool required = false;

  void validate() const;  ///< a non-empty id; throws FieldError
  template <class Archive>
  void serialize(Archive& a) {
    a.required_field("id", id);
    a.required_field("text", text);
    a.field("aspect", aspect);
    a.field("kind", kind);  // required: no kind before it is read
    if (kind) fields.form = kind->form();
    a.required_field("parameters", fields);
    a.field("holds_if", rule);
    a.required_field("required", required);
  }
};

/// A claims file (configs/claims/paper.yaml), one field list for its keys.
struct ClaimsFile {
  std::string file;
  BootstrapSettings bootstrap;
  ZeroRule zero_rule = ZeroRule::kResolutionFloor;    ///< how the tables' relative costs are made
  std::string paper_tables_file;                      ///< `paper_tables` as written; "" none
  std::optional<std::filesystem::path> paper_tables;  ///< resolved against the claims file's folder
  std::vector<Claim> claims;

  void validate() const;  ///< at least one claim, no id twice; throws FieldError
  template <class Archive>
  void serialize(Archive& a) {
    a.field("bootstrap", bootstrap);
    a.field("zero_rule", zero_rule);
    a.field("paper_tables", paper_tables_file);
    a.field("claims", claims);
  }
};

/// Read a claims file and check every name it uses against the folder's (`tables`). Throws
/// InputError naming the file, line and field (malformed YAML, an unknown key or kind, a method,
/// environment or true cost the folder does not have, a repeated id, a band with low > high).
ClaimsFile load_claims_file(const std::filesystem::path& file, const Tables& tables);

/// One level of the bootstrap for one claim.
struct ClaimInterval {
  bool available = false;      ///< false: the folder has no trials to resample (tables only)
  PercentileInterval interval;
  bool confident = false;      ///< the whole interval gives the point verdict
};

/// The second opinion: the claim's value on each of its environments alone.
struct EnvironmentVote {
  std::vector<std::string> environments;
  std::vector<double> values;
  std::vector<bool> holds_in;
  int holding = 0;
  bool holds = false;  ///< holding >= half of the environments
};

struct ClaimResult {
  Claim claim;                      ///< a copy: a report outlives the file it was checked from
  double value = 0;                 ///< on the folder's tables
  bool holds = false;               ///< the verdict
  ClaimInterval trials;             ///< trial-level bootstrap
  ClaimInterval environments;       ///< environment-level bootstrap
  EnvironmentVote vote;
  std::map<std::string, double> totals;  ///< T of every method the claim names
};

struct ClaimsReport {
  std::string folder, claims_file, config_digest;
  std::string source = "runs";      ///< "runs" (the records) or "tables" (tables.json only)
  BootstrapSettings bootstrap;
  RelativeRule relative_rule;
  std::vector<ClaimResult> results;
  std::optional<PaperComparison> paper;
  bool required_hold = true;        ///< every claim marked required holds
};

/// Check every claim on `tables` (built from `trials`, collect_cell_trials order, with the file's
/// zero rule) with the file's bootstrap; `trials_recorded` false when each cell's trials are only
/// its mean (no trial-level interval then). Deterministic for the file's seed.
ClaimsReport check_claims(const ClaimsFile& file, const Tables& tables, const std::vector<CellTrials>& trials,
                          bool trials_recorded = true);

/// `formbench claims FOLDER [FILE]` short of writing: read the folder (its run records, or, when it
/// has no manifest, its tables.json), build the tables with the file's zero rule, check the claims
/// and compare with the paper's tables the file names. Throws InputError (a bad folder or file).
ClaimsReport check_claims_on_folder(const std::filesystem::path& folder, const std::filesystem::path& claims_file);

/// claims.json (docs/results.md). /2.1: claims_file and paper_comparison.paper_tables relative to
/// the folder and folder its name (/2: as given), so the file is the same in every checkout.
inline constexpr SchemaVersion kClaimsSchema{"formbench.claims", 2, 1};
/// claims.json of `report` (its folder and files as the command was given them).
std::string claims_to_json(const ClaimsReport& report);
/// The readable report `formbench claims` prints.
std::string claims_to_text(const ClaimsReport& report);

}  // namespace formbench
