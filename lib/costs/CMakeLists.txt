# formbench::costs: line of sight, the true costs (value only) and the surrogate's basis
# functions (value + analytic gradient), each chosen by name from a registry.
formbench_library(costs
  DEPENDS formbench::scene formbench::core)
# GCC and Clang note that a 32-byte vector passed by value has another ABI with AVX: the lane
# helpers (lane_exp.hpp) are always inlined, so no Double4 crosses a call. Only where they are used.
target_compile_options(formbench_costs PRIVATE -Wno-psabi)
# From how many agents the Gaussian bases sum in lanes (gaussian_sums.hpp); only a comparison
# build changes it.
set(FORMBENCH_GAUSSIAN_LANES_MIN_AGENTS 5 CACHE STRING "Team size from which the Gaussian bases sum in lanes")
if(NOT FORMBENCH_GAUSSIAN_LANES_MIN_AGENTS EQUAL 5)
  target_compile_definitions(formbench_costs PUBLIC FORMBENCH_GAUSSIAN_LANES_MIN_AGENTS=${FORMBENCH_GAUSSIAN_LANES_MIN_AGENTS})
endif()
