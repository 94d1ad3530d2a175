formbench_add_test(costs_test
  SOURCES line_of_sight_test.cpp true_costs_test.cpp basis_functions_test.cpp basis_set_test.cpp neighbour_selection_test.cpp gaussian_sums_test.cpp
  LIBS formbench::costs ${FORMBENCH_TEST_ALLOCATION_HOOKS})
