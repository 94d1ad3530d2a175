#pragma once
// The RunFunction of an experiment: one RunSpec -> its run record (spec + trial result).
#include "formbench/experiment/batch_runner.hpp"
#include "formbench/experiment/experiment_config.hpp"

namespace formbench {

/// `trace_csv`, when not empty, receives the run's per-step trace (formbench trial --trace). A
/// failing trial gives a failed record (run_trial catches it); nothing of the trial throws.
RunRecord run_one(const Experiment& experiment, const RunSpec& spec, const std::string& trace_csv = "");
RunFunction make_run_function(const Experiment& experiment);

}  // namespace formbench
