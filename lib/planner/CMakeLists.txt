# formbench::planner: adaptive weights (rank-one statistics, constrained weight fits), Adam,
# the formation planner and Algorithm 1. Sources are listed explicitly; each appears once written.
set(planner_sources
  src/rank_one_statistics.cpp
  src/weight_fit.cpp
  src/adam.cpp
  src/formation_planner.cpp
  src/adaptive_weights.cpp)
set(present)
foreach(s ${planner_sources})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${s})
    list(APPEND present ${s})
  endif()
endforeach()
if(NOT present)
  return()  # nothing written yet
endif()
add_library(formbench_planner ${present})
add_library(formbench::planner ALIAS formbench_planner)
target_include_directories(formbench_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(formbench_planner PUBLIC formbench::qp formbench::ipopt formbench::core)
if(TARGET formbench::costs)
  target_link_libraries(formbench_planner PUBLIC formbench::costs)
endif()
