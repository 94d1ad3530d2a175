# formbench::planner: adaptive weights (rank-one statistics, constrained weight fits), Adam,
# the formation planner and Algorithm 1.
formbench_library(planner
  SOURCES src/rank_one_statistics.cpp src/weight_fit.cpp src/adam.cpp src/formation_planner.cpp
          src/adaptive_weights.cpp
  DEPENDS formbench::qp formbench::ipopt formbench::costs formbench::core)
