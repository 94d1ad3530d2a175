formbench_add_test(planner_test SOURCES weight_fit_test.cpp adam_test.cpp adaptive_weights_test.cpp
                   planned_neighbours_test.cpp LIBS formbench::planner ${FORMBENCH_TEST_ALLOCATION_HOOKS})
