formbench_add_test(planner_test SOURCES weight_fit_test.cpp adam_test.cpp adaptive_weights_test.cpp
                   planned_neighbours_test.cpp convergence_probe_test.cpp
                   LIBS formbench::planner formbench::methods ${FORMBENCH_TEST_ALLOCATION_HOOKS})
