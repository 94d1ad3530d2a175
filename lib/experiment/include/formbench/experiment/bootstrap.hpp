#pragma once
// The claims' bootstrap over trials: each resample redraws, independently within every
// (true cost, environment, method) cell, as many trials as the cell has, with replacement, and
// rebuilds the tables from them (means, relative costs, ranks, totals: tables_from_trials).
// Resample k draws from its own generator, seeded derive_seed(seed, {"bootstrap", k}), so the
// result is the same for a seed whatever order or thread computes the resamples.
#include <cstdint>
#include <vector>

#include "formbench/experiment/tables.hpp"

namespace formbench {

/// Resample `index` of the trials of `t`'s cells (`trials` in the order of Tables::cells).
Tables bootstrap_resample(const Tables& t, const std::vector<CellTrials>& trials, std::uint64_t seed,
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
