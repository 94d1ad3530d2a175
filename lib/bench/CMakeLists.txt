# formbench::bench: the measurements behind `formbench bench` and docs/performance.md (throughput
# of each method, certificate QP, planner and weight fits, whole experiments, peak memory,
# allocations per simulation step). Nothing here is on a run's path: it only times library code.
formbench_library(bench
  DEPENDS formbench::experiment formbench::methods formbench::planner formbench::sim
          formbench::costs formbench::control formbench::core)
# What machine_info() reports about the build (the figures mean little without it).
string(TOUPPER "${CMAKE_BUILD_TYPE}" formbench_bench_build_type)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${formbench_bench_build_type}}" formbench_bench_flags)
# On the whole target, not on the two files that read them: a source with definitions of its
# own is left out of the unity build (cmake/BuildSpeed.cmake).
target_compile_definitions(formbench_bench PRIVATE
  "FORMBENCH_BENCH_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\"" "FORMBENCH_BENCH_CXX_FLAGS=\"${formbench_bench_flags}\""
  "FORMBENCH_BENCH_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\""
  "FORMBENCH_BENCH_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")

# The counting allocator (formbench::allocation_hooks, lib/core) replaces malloc in the
# executable that links it: the formbench binary only when asked (scripts/bench does, in its own
# build folder); otherwise the allocation section reports it unavailable.
option(FORMBENCH_BENCH_COUNT_ALLOCATIONS
       "Link the counting allocator into the formbench binary so `formbench bench` reports allocations per step" OFF)
if(FORMBENCH_BENCH_COUNT_ALLOCATIONS)
  if(FORMBENCH_SANITIZE)
    message(FATAL_ERROR "FORMBENCH_BENCH_COUNT_ALLOCATIONS replaces malloc, which the sanitizers also do; use one or the other")
  endif()
  # $<TARGET_OBJECTS> on a link line carries no build order, hence the explicit dependency.
  target_link_libraries(formbench_bench INTERFACE $<TARGET_OBJECTS:formbench_allocation_hooks>)
  add_dependencies(formbench_bench formbench_allocation_hooks)
endif()
