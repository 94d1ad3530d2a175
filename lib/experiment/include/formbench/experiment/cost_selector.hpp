#pragma once
// CostSelector: the true costs a row of the tables or a claim sums over: one true cost, or every
// true cost of the result folder (the paper's Table 2 "Total Sum", the tables' overall rows).
// Files spell "every" as the word ALL (tables.csv's first column, a claim's `true_cost`); only
// the readers and writers of those files turn the word into the selector and back.
#include <optional>
#include <stdexcept>
#include <string>

namespace formbench {

/// How tables.csv and claims files write CostSelector::every().
inline constexpr const char* kEveryTrueCostWord = "ALL";

class CostSelector {
 public:
  CostSelector() = default;  ///< every()
  static CostSelector every() { return CostSelector(); }
  static CostSelector one(std::string cost) { return CostSelector(std::move(cost)); }
  /// The selector a file's word stands for: ALL is every(), any other word one(word).
  static CostSelector from_word(const std::string& word) {
    return word == kEveryTrueCostWord ? every() : one(word);
  }

  bool is_every() const { return !cost_; }
  /// The one true cost; throws std::logic_error for every().
  const std::string& name() const {
    if (!cost_) throw std::logic_error("CostSelector: every() has no single true cost");
    return *cost_;
  }
  /// Whether it is one(cost).
  bool is_one(const std::string& cost) const { return cost_ && *cost_ == cost; }
  /// Whether the selector sums the true cost `cost`.
  bool selects(const std::string& cost) const { return !cost_ || *cost_ == cost; }
  /// The word of the files: the cost's name, or ALL.
  std::string word() const { return cost_ ? *cost_ : std::string(kEveryTrueCostWord); }
  bool operator==(const CostSelector&) const = default;

 private:
  explicit CostSelector(std::string cost) : cost_(std::move(cost)) {}
  std::optional<std::string> cost_;  ///< nullopt: every true cost
};

}  // namespace formbench
