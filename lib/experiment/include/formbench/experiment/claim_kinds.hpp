#pragma once
// The kinds of claim a claims file (configs/claims/*.yaml, docs/results.md) can state about a
// result folder's tables. Each kind turns its parameters into one number, the claim's value:
//
//   T(M)  = sum over the claim's environments and true costs of M's relative cost (true_cost ALL:
//           every true cost of the folder, the paper's Table 2 "Total Sum"; a cost name: Table 1)
//
//   mean_reduction   methods P, baselines S: mean over the pairs (P, S) of 1 - T(P) / T(S)
//   least_reduction  methods P, baselines S: min over the pairs (P, S) of 1 - T(P) / T(S)
//                    (> 0: every P below every S)
//   lead_margin      method M, others O:    min over O of 1 - T(M) / T(O)
//   worst_ratio      method M, others O:    T(M) / max over O of T(O)
//   ratio            method M, reference F: T(M) / T(F)
//
// `others` defaults to every other method of the folder, `environments` to every environment.
#include <map>
#include <string>
#include <vector>

#include "formbench/experiment/tables.hpp"

namespace formbench {

class YamlReader;

/// What a claim is about; which fields a kind uses is listed above.
struct ClaimParameters {
  CostSelector true_cost;                ///< a true cost of the folder, or every one (`true_cost: ALL`)
  std::vector<std::string> environments; ///< resolved: never empty
  std::vector<std::string> methods;      ///< the subject(s): P, or {M}
  std::vector<std::string> others;       ///< S, O or {F}
};

class ClaimKind {
 public:
  virtual ~ClaimKind() = default;
  virtual const char* name() const = 0;
  /// Read and check the `parameters` map of a claim against the folder's names (`tables`); throws
  /// InputError located at the offending field.
  virtual ClaimParameters read(YamlReader& parameters, const Tables& tables) const = 0;
  /// The value over the cells of `p` (NaN or infinite when a total it divides by is 0).
  virtual double value(const Tables& tables, const ClaimParameters& p) const = 0;
  /// The parameters as they appear in claims.json.
  virtual nlohmann::json to_json(const ClaimParameters& p) const = 0;
};

/// The registry: nullptr for an unknown name.
const ClaimKind* find_claim_kind(const std::string& name);
std::vector<std::string> claim_kind_names();

/// T(M) above over the cells of `p` (cells without a relative cost count 0, as in the tables'
/// totals).
double relative_total(const Tables& tables, const std::string& method, const ClaimParameters& p);

}  // namespace formbench
