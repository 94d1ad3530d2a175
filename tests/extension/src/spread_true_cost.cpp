// A test-only true cost, to show what adding one costs: this file and its registration line.
// spread = mean distance of the agents from the payload [m].
#include "formbench/costs/true_costs.hpp"

namespace {

double spread(const formbench::TrueCostInput& in) {
  if (in.agents.cols() == 0) return 0.0;
  double sum = 0.0;
  for (Eigen::Index j = 0; j < in.agents.cols(); ++j) sum += (in.agents.col(j) - in.context.payload).norm();
  return sum / static_cast<double>(in.agents.cols());
}

const bool spread_registered = formbench::register_true_cost(
    {"spread", "m", "test-only: mean agent-payload distance", {}, true, &spread});

}  // namespace
