#include "formbench/experiment/trial_runner.hpp"

#include "formbench/methods/trial.hpp"

namespace formbench {

nlohmann::json run_one(const Experiment& e, const RunSpec& spec, const std::string& trace_csv) {
  TrialRequest request;
  request.steps = e.steps;
  request.seed = spec.seed;
  request.observed_true_cost = spec.true_cost == kAllTrueCosts ? "" : spec.true_cost;
  request.trace_csv = trace_csv;
  nlohmann::json record = to_json(spec);
  record["schema"] = "formbench.run/1";
  record.update(to_json(run_trial(e.environments.at(spec.environment), e.methods.at(spec.method),
                                  e.trial, request)));
  return record;
}

RunFunction make_run_function(const Experiment& e) {
  return [&e](const RunSpec& spec) { return run_one(e, spec); };
}

}  // namespace formbench
