# formbench::planner: adaptive weights (rank-one statistics, constrained weight fits), Adam,
# the formation planner and Algorithm 1.
add_library(formbench_planner
  src/rank_one_statistics.cpp
  src/weight_fit.cpp
  src/adam.cpp
  src/formation_planner.cpp
  src/adaptive_weights.cpp)
add_library(formbench::planner ALIAS formbench_planner)
target_include_directories(formbench_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(formbench_planner PUBLIC formbench::qp formbench::ipopt formbench::costs formbench::core)
