# formbench::costs: line of sight, the true costs (value only) and the surrogate's basis
# functions (value + analytic gradient), each chosen by name from a registry.
formbench_library(costs
  SOURCES src/cost_context.cpp src/neighbour_weight.cpp
          src/min_cost_assignment.cpp src/neighbour_selection.cpp src/true_costs.cpp
          src/gaussian_sums.cpp src/basis_functions.cpp src/basis_set.cpp
  DEPENDS formbench::scene formbench::core)
