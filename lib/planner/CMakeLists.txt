# formbench::planner: adaptive weights (rank-one statistics, constrained weight fits), Adam,
# the formation planner and Algorithm 1.
formbench_library(planner
  DEPENDS formbench::qp formbench::ipopt formbench::costs formbench::core)
