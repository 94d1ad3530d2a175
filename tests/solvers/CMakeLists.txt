formbench_add_test(solvers_test SOURCES goldfarb_idnani_test.cpp
  LIBS formbench::qp formbench::ipopt formbench::core)
