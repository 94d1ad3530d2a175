#include "formbench/experiment/relative_rule.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "formbench/experiment/tables.hpp"

namespace formbench {

RelativeRule RelativeRule::resolution_of_steps(int steps) {
  if (steps < 1) throw std::invalid_argument("the zero rule's floor needs a positive number of steps");
  return resolution(1.0 / steps, "one event per trial: 1 / " + std::to_string(steps) + " steps");
}

RelativeRule RelativeRule::resolution(double floor, std::string basis) {
  RelativeRule r;
  r.zero_rule = ZeroRule::kResolutionFloor;
  r.floor = floor;
  r.basis = std::move(basis);
  r.validate();
  return r;
}

RelativeRule RelativeRule::lowest_positive(double floor, std::string basis) {
  RelativeRule r;
  r.zero_rule = ZeroRule::kLowestPositive;
  r.floor = floor;
  r.basis = std::move(basis);
  return r;
}

void RelativeRule::validate() const {
  if (zero_rule == ZeroRule::kResolutionFloor && !(std::isfinite(floor) && floor > 0))
    throw std::invalid_argument("zero rule resolution_floor: the floor must be positive and finite (got " +
                                format_number(floor) + ")");
}

std::string RelativeRule::describe() const {
  if (zero_rule == ZeroRule::kLowestPositive)
    return "relative = mean / lowest positive mean among methods for the same environment and true cost; "
           "a mean of 0 gives relative 0; all means 0 give relative 1";
  return "relative = max(mean, f) / max(best mean, f) among methods for the same environment and true cost, "
         "f = " + format_number(floor) + " (" + basis + "); the best method gets 1";
}

double RelativeRule::relative(double mean, double best, double lowest_positive) const {
  if (zero_rule == ZeroRule::kLowestPositive) return lowest_positive > 0 ? mean / lowest_positive : 1.0;
  return std::max(mean, floor) / std::max(best, floor);
}

}  // namespace formbench
