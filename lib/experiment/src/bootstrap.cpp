#include "formbench/experiment/bootstrap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "formbench/core/random.hpp"

namespace formbench {

Tables bootstrap_resample(const Tables& t, const std::vector<CellTrials>& trials, std::uint64_t seed,
                          int index) {
  Rng rng(derive_seed(seed, {"bootstrap", std::to_string(index)}));
  std::vector<CellTrials> drawn(trials.size());
  for (std::size_t c = 0; c < trials.size(); ++c) {
    const std::vector<double>& from = trials[c].values;
    drawn[c].failed = trials[c].failed;
    drawn[c].values.reserve(from.size());
    for (std::size_t k = 0; k < from.size(); ++k) drawn[c].values.push_back(from[rng.below(from.size())]);
  }
  return tables_from_trials(t.true_costs, t.environments, t.methods, drawn);
}

PercentileInterval percentile_interval(std::vector<double> values, double level) {
  PercentileInterval out;
  const auto finite_end = std::partition(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
  out.undefined = static_cast<int>(values.end() - finite_end);
  values.erase(finite_end, values.end());
  if (values.empty()) {
    out.low = out.high = std::numeric_limits<double>::quiet_NaN();
    return out;
  }
  std::sort(values.begin(), values.end());
  auto quantile = [&](double q) {
    const double h = q * static_cast<double>(values.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
  };
  out.low = quantile((1.0 - level) / 2.0);
  out.high = quantile((1.0 + level) / 2.0);
  return out;
}

}  // namespace formbench
