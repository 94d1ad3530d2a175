#include "formbench/experiment/trial_runner.hpp"

#include "formbench/methods/trial.hpp"

namespace formbench {

RunRecord run_one(const Experiment& e, const RunSpec& spec, const std::string& trace_csv) {
  TrialRequest request;
  request.steps = e.steps;
  request.seed = spec.seed;
  request.observed_true_cost = spec.true_cost.is_every() ? "" : spec.true_cost.name();
  request.trace_csv = trace_csv;
  return make_run_record(spec, run_trial(e.environments.at(spec.environment), e.methods.at(spec.method), e.trial,
                                         request));
}

RunFunction make_run_function(const Experiment& e) {
  return [&e](const RunSpec& spec) { return run_one(e, spec); };
}

}  // namespace formbench
