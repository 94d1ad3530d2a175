# formbench::costs: line of sight, the true costs (value only) and the surrogate's basis
# functions (value + analytic gradient), each chosen by name from a registry.
add_library(formbench_costs
  src/cost_context.cpp
  src/neighbour_weight.cpp
  src/min_cost_assignment.cpp
  src/neighbour_selection.cpp
  src/true_costs.cpp
  src/basis_functions.cpp
  src/basis_set.cpp)
add_library(formbench::costs ALIAS formbench_costs)
target_include_directories(formbench_costs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(formbench_costs PUBLIC formbench::scene formbench::core)
