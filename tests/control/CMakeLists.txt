formbench_add_test(control_test
  SOURCES
    lyapunov_controller_test.cpp
    box_shape_test.cpp
    stress_matrix_test.cpp
    affine_formation_test.cpp
  LIBS formbench::control formbench::core ${FORMBENCH_TEST_ALLOCATION_HOOKS})
