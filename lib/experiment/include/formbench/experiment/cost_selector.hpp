#pragma once
// CostSelector: the true costs a row of the tables, a claim or a run is about: one true cost, or
// every true cost (the paper's Table 2 "Total Sum", the tables' overall rows; a run of a method
// that observes no true cost, scored on every one). Files spell "every" as a word: ALL in
// tables.csv's first column and a claim's `true_cost` (word()), all in run ids, run seeds, run
// records, the manifest's runs and the run cache's keys (run_word()). Only the readers and
// writers of those files turn a word into the selector and back.
#include <optional>
#include <stdexcept>
#include <string>

namespace formbench {

/// How tables.csv and claims files write CostSelector::every().
inline constexpr const char* kEveryTrueCostWord = "ALL";
/// How run ids, seeds and records write CostSelector::every() (a run scored on every true cost).
inline constexpr const char* kRunEveryTrueCostWord = "all";

class CostSelector {
 public:
  CostSelector() = default;  ///< every()
  static CostSelector every() { return CostSelector(); }
  static CostSelector one(std::string cost) { return CostSelector(std::move(cost)); }
  /// The selector a tables or claims file's word stands for: ALL is every(), any other word one(word).
  static CostSelector from_word(const std::string& word) { return from(word, kEveryTrueCostWord); }
  /// The selector a run record's word stands for: all is every(), any other word one(word).
  static CostSelector from_run_word(const std::string& word) { return from(word, kRunEveryTrueCostWord); }

  bool is_every() const { return !cost_; }
  /// The one true cost; throws std::logic_error for every().
  const std::string& name() const {
    if (!cost_) throw std::logic_error("CostSelector: every() has no single true cost");
    return *cost_;
  }
  /// Whether it is one(cost).
  bool is_one(const std::string& cost) const { return cost_ && *cost_ == cost; }
  /// Whether the selector sums (a run: is scored on) the true cost `cost`.
  bool selects(const std::string& cost) const { return !cost_ || *cost_ == cost; }
  /// The word of tables and claims files: the cost's name, or ALL.
  std::string word() const { return cost_ ? *cost_ : std::string(kEveryTrueCostWord); }
  /// The word of run ids, seeds and records: the cost's name, or all.
  std::string run_word() const { return cost_ ? *cost_ : std::string(kRunEveryTrueCostWord); }
  bool operator==(const CostSelector&) const = default;

 private:
  explicit CostSelector(std::string cost) : cost_(std::move(cost)) {}
  static CostSelector from(const std::string& word, const char* every_word) {
    return word == every_word ? every() : one(word);
  }
  std::optional<std::string> cost_;  ///< nullopt: every true cost
};

}  // namespace formbench
