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
// A claim's `parameters` map is read by one field list (ClaimParameterFields, the keys of the
// kind's form), then resolved against the folder's names (resolve_claim_parameters).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "formbench/core/fields.hpp"
#include "formbench/experiment/tables.hpp"

namespace formbench {

/// Which keys a kind's `parameters` take: methods + baselines (the reductions), method + others
/// (lead_margin, worst_ratio) or method + reference (ratio).
enum class ClaimForm { kMethodsAgainstBaselines, kMethodAgainstOthers, kMethodAgainstReference };

/// A claim's `parameters` map as the file writes it (names unchecked against a folder).
struct ClaimParameterFields {
  ClaimForm form = ClaimForm::kMethodsAgainstBaselines;  ///< the claim kind's, not a key
  std::string true_cost;  ///< a true cost of the folder, or ALL (every one)
  std::optional<std::vector<std::string>> environments;  ///< absent: every environment of the folder
  std::vector<std::string> methods, baselines;           ///< kMethodsAgainstBaselines
  std::string method;                                    ///< the other forms
  std::optional<std::vector<std::string>> others;        ///< kMethodAgainstOthers; absent: every other method
  std::string reference;                                 ///< kMethodAgainstReference

  /// The checks that need no folder: lists not empty, the subject not among what it is compared with.
  void validate() const;
  template <class Archive>
  void serialize(Archive& a) {
    a.required_field("true_cost", true_cost);
    a.field("environments", environments);
    switch (form) {
      case ClaimForm::kMethodsAgainstBaselines:
        a.required_field("methods", methods);
        a.required_field("baselines", baselines);
        break;
      case ClaimForm::kMethodAgainstOthers:
        a.required_field("method", method);
        a.field("others", others);
        break;
      case ClaimForm::kMethodAgainstReference:
        a.required_field("method", method);
        a.required_field("reference", reference);
        break;
    }
  }
};

/// What a claim is about, resolved against a folder; which fields a kind uses is listed above.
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
  /// The keys its `parameters` take.
  virtual ClaimForm form() const = 0;
  /// The value over the cells of `p` (NaN or infinite when a total it divides by is 0).
  virtual double value(const Tables& tables, const ClaimParameters& p) const = 0;
};

/// The registry: nullptr for an unknown name.
const ClaimKind* find_claim_kind(const std::string& name);
std::vector<std::string> claim_kind_names();

/// A claim's `kind` field: one of claim_kind_names(), read and written by its name (null: not
/// read yet, so the key is required).
class ClaimKindRef {
 public:
  ClaimKindRef(const ClaimKind* kind = nullptr) : kind_(kind) {}  // NOLINT: a kind is its reference
  const ClaimKind* operator->() const { return kind_; }
  const ClaimKind* get() const { return kind_; }
  explicit operator bool() const { return kind_ != nullptr; }
  void read_field(YamlReader& reader, const std::string& key);
  nlohmann::json write_field() const { return kind_ ? nlohmann::json(kind_->name()) : nlohmann::json(nullptr); }

 private:
  const ClaimKind* kind_;
};

/// `fields` checked against the folder's names (`tables`), the defaults filled in from them.
/// Throws FieldError naming the key (relative to the `parameters` map).
ClaimParameters resolve_claim_parameters(const ClaimParameterFields& fields, const Tables& tables);
/// The fields of resolved `p` in `form`, every default written out: claims.json's `parameters`.
ClaimParameterFields claim_parameter_fields(const ClaimParameters& p, ClaimForm form);

/// T(M) above over the cells of `p` (cells without a relative cost count 0, as in the tables'
/// totals).
double relative_total(const Tables& tables, const std::string& method, const ClaimParameters& p);

}  // namespace formbench
