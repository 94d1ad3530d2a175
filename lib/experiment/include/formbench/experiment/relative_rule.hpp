#pragma once
// The zero rule of the relative cost (the paper's "Evaluation Metrics": each mean divided by the
// least mean of its environment and true cost). The paper's tables give the best method 1.00 in
// every row; a mean of 0 makes that division undefined. The two rules (docs/results.md, "The zero
// rule", has the argument):
//
//   resolution_floor (default)  relative = max(mean, f) / max(best, f),  best = min over methods
//       f is the measurement's resolution: one event per trial, f = 1 / steps per step (a per-step
//       count such as violation cannot have a trial mean between 0 and 1 / steps). The best method
//       is exactly 1; a mean below f is told apart from neither 0 nor the best; no ratio exceeds
//       largest mean / f.
//   lowest_positive (formbench.tables/1)  relative = mean / least positive mean; a mean of 0 gets
//       0, all means 0 give 1. Kept so older folders can be read as they were written.
#include <span>
#include <string>

#include "formbench/core/fields.hpp"

namespace formbench {

enum class ZeroRule { kResolutionFloor, kLowestPositive };
inline std::span<const EnumChoice<ZeroRule>> enum_choices(ZeroRule) {
  static constexpr EnumChoice<ZeroRule> kChoices[] = {{ZeroRule::kResolutionFloor, "resolution_floor"},
                                                      {ZeroRule::kLowestPositive, "lowest_positive"}};
  return kChoices;
}

struct RelativeRule {
  ZeroRule zero_rule = ZeroRule::kResolutionFloor;
  /// f, the resolution, in the true costs' units per step: the floor of resolution_floor; kept
  /// with lowest_positive too (0 when unknown), so the tables can be rebuilt under either rule.
  double floor = 0;
  std::string basis;  ///< where f comes from, in words (tables.json, claims.json)

  /// The default of tables and claims for trials of `steps` steps: f = 1 / steps.
  static RelativeRule resolution_of_steps(int steps);
  /// The same rule with a floor given directly (e.g. a printed table's precision).
  static RelativeRule resolution(double floor, std::string basis);
  /// formbench.tables/1's rule, with the resolution when it is known.
  static RelativeRule lowest_positive(double floor = 0, std::string basis = "");

  /// Throws std::invalid_argument when resolution_floor has no positive finite floor.
  void validate() const;
  /// The rule in words, with its floor.
  std::string describe() const;

  /// Relative cost of `mean` in a row whose least mean is `best` and least positive mean
  /// `lowest_positive` (0 when no mean is positive).
  double relative(double mean, double best, double lowest_positive) const;
};

}  // namespace formbench
