#include "formbench/experiment/bootstrap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "formbench/core/join.hpp"
#include "formbench/core/random.hpp"

namespace formbench {
namespace {

std::size_t position_of(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw std::invalid_argument("bootstrap: '" + name + "' is not an environment of the tables");
  return static_cast<std::size_t>(it - names.begin());
}

/// The tables whose environment slot j holds environment sources[j]'s trials, redrawn with `rng`:
/// slots in order, then methods, then the run groups of the method in true-cost order (the cells
/// of one "all" group share one draw).
Tables redraw(const Tables& t, const std::vector<CellTrials>& trials, const std::vector<std::string>& slot_names,
              const std::vector<std::size_t>& sources, Rng& rng) {
  const std::size_t nc = t.true_costs.size(), ne = t.environments.size(), nm = t.methods.size();
  if (trials.size() != nc * ne * nm)
    throw std::logic_error("bootstrap: one CellTrials per (true cost, environment, method) expected");
  const std::size_t slots = slot_names.size();
  std::vector<CellTrials> drawn(nc * slots * nm);
  std::vector<std::size_t> picks;
  for (std::size_t j = 0; j < slots; ++j)
    for (std::size_t m = 0; m < nm; ++m) {
      // The draw of this (slot, method)'s "all" runs, and the cell it was made for.
      const CellTrials* all_cell = nullptr;
      std::vector<std::size_t> all_picks;
      for (std::size_t c = 0; c < nc; ++c) {
        const CellTrials& from = trials[(c * ne + sources[j]) * nm + m];
        const std::size_t n = from.values.size();
        const bool paired = from.runs_true_cost && from.runs_true_cost->is_every();
        const std::vector<std::size_t>* use = &picks;
        if (paired && all_cell) {
          // One trajectory per trial scores every cost: its cells have the same ok trials.
          if (all_cell->values.size() != n || all_cell->trial_ids != from.trial_ids)
            throw std::logic_error("bootstrap: the cells of one 'all' run group have different trials");
          use = &all_picks;
        } else {
          picks.clear();
          for (std::size_t k = 0; k < n; ++k) picks.push_back(static_cast<std::size_t>(rng.below(n)));
          if (paired) {
            all_cell = &from;
            all_picks = picks;
          }
        }
        CellTrials& to = drawn[(c * slots + j) * nm + m];
        to.failed = from.failed;
        to.runs_true_cost = from.runs_true_cost;
        // Only the values feed tables_from_trials: the drawn cells carry no trial ids.
        to.values.reserve(n);
        for (std::size_t p : *use) to.values.push_back(from.values[p]);
      }
    }
  return tables_from_trials(t.true_costs, slot_names, t.methods, drawn, t.relative_rule);
}

}  // namespace

Tables bootstrap_resample(const Tables& t, const std::vector<CellTrials>& trials, std::uint64_t seed,
                          int index) {
  Rng rng(derive_seed(seed, {"bootstrap", std::to_string(index)}));
  std::vector<std::size_t> identity(t.environments.size());
  for (std::size_t e = 0; e < identity.size(); ++e) identity[e] = e;
  return redraw(t, trials, t.environments, identity, rng);
}

Tables bootstrap_resample_environments(const Tables& t, const std::vector<CellTrials>& trials,
                                       const std::vector<std::string>& environments, std::uint64_t seed,
                                       int index) {
  if (environments.empty()) throw std::invalid_argument("bootstrap: no environment to resample");
  Rng rng(derive_seed(seed, {"bootstrap-environments", join(environments, ","), std::to_string(index)}));
  std::vector<std::size_t> sources;
  for (std::size_t j = 0; j < environments.size(); ++j)
    sources.push_back(position_of(t.environments, environments[rng.below(environments.size())]));
  return redraw(t, trials, environments, sources, rng);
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
