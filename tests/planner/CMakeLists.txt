formbench_add_test(planner_test SOURCES weight_fit_test.cpp adam_test.cpp LIBS formbench::planner)
