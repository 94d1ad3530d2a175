#pragma once
// The claims' bootstrap, at two levels. Both rebuild the tables from the drawn trials (means,
// relative costs, ranks, totals: tables_from_trials, with the tables' own zero rule).
//
//   trial level        every environment kept; within each (environment, method), the trials are
//                      redrawn with replacement, as many as there are.
//   environment level  the claim's environments redrawn with replacement (slot j of the list
//                      takes the data of a drawn environment, so an environment can fill two
//                      slots), then the trials within each slot as above, independently per slot.
//
// Pairing: a run of CostSelector::every() (a method that observes no true cost: FP, FS, AF) is one
// trajectory scored on every true cost, so its P, O and V cells of one environment take the same
// drawn trials. A method observing the true cost (FP-AW) has separate runs per cost, and each
// cost's trials are drawn on their own. Resample k draws from its own generator, seeded
// derive_seed(seed, {"bootstrap", k}) (trial level) or derive_seed(seed, {"bootstrap-environments",
// the environments joined by ',', k}), so the result is the same for a seed whatever order or
// thread computes the resamples.
#include <cstdint>
#include <string>
#include <vector>

#include "formbench/experiment/tables.hpp"

namespace formbench {

/// Trial-level resample `index` of `t` (`trials` in the order of Tables::cells).
Tables bootstrap_resample(const Tables& t, const std::vector<CellTrials>& trials, std::uint64_t seed,
                          int index);

/// Environment-level resample `index` over `environments` (names of `t`, at least one): the
/// result's environments are `environments`, each slot holding a drawn environment's trials.
Tables bootstrap_resample_environments(const Tables& t, const std::vector<CellTrials>& trials,
                                       const std::vector<std::string>& environments, std::uint64_t seed,
                                       int index);

struct PercentileInterval {
  double low = 0, high = 0;
  int undefined = 0;  ///< values that were not finite (a total of 0 divided by), left out
};

/// The central `level` percentile interval of `values` (quantiles (1 - level) / 2 and
/// (1 + level) / 2, linearly interpolated between order statistics: Hyndman-Fan type 7).
/// NaN bounds when no value is finite.
PercentileInterval percentile_interval(std::vector<double> values, double level);

}  // namespace formbench
