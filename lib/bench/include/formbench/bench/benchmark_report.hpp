#pragma once
// The human-readable report of `formbench bench`: one plain-text table per section that ran
// (medians with min-max spread), then the targets with met / not met.
#include <string>

#include "formbench/bench/bench_results.hpp"

namespace formbench {

std::string format_bench_report(const BenchResults& results);

}  // namespace formbench
