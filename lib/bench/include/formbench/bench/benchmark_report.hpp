#pragma once
// The human-readable report of `formbench bench`: one plain-text table per section of the JSON
// from run_benchmarks (medians with min-max spread), then the targets with met / not met.
#include <nlohmann/json.hpp>
#include <string>

namespace formbench {

std::string format_bench_report(const nlohmann::json& results);

}  // namespace formbench
