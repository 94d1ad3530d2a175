#pragma once
// Run records made by hand for the tests of tables and claims: the identity a batch would give
// (the id as enumerate_runs makes it) and the means given.
#include <map>
#include <string>

#include "formbench/experiment/run_record.hpp"

namespace formbench::test {

/// The record of trial `trial` of `method` in `env` observing `cost`, the run record's word ("all":
/// scored on every true cost, CostSelector::every()); failed, without means, when `ok` is false.
inline RunRecord run_record(const std::string& env, const std::string& method, const std::string& cost, int trial,
                            const std::map<std::string, double>& means, bool ok = true) {
  RunRecord r;
  r.id = env + "__" + method + "__" + cost + "__t" + std::to_string(trial);
  r.environment = env;
  r.method = method;
  r.true_cost = CostSelector::from_run_word(cost);
  r.trial = trial;
  r.status = ok ? RunStatus::kOk : RunStatus::kFailed;
  if (ok) r.means = means;
  return r;
}

}  // namespace formbench::test
