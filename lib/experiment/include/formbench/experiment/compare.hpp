#pragma once
// Regression check between two table sets: every relative cost and total of CURRENT is compared
// with BASELINE. A cell "moved" when |current - baseline| > tolerance * max(1, |baseline|), when it
// exists in one and not the other, or when its failed count changed.
#include <string>
#include <vector>

#include "formbench/experiment/tables.hpp"

namespace formbench {

struct CellDrift {
  std::string true_cost, environment, method;
  std::string what;  ///< human-readable: "relative 1.20 -> 1.35 (+12.5%)", "missing in current", ...
};

std::vector<CellDrift> compare_tables(const Tables& current, const Tables& baseline, double tolerance);

}  // namespace formbench
