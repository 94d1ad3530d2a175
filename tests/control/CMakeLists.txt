formbench_add_test(control_test
  SOURCES
    allocation_counter.cpp
    lyapunov_controller_test.cpp
    box_shape_test.cpp
    stress_matrix_test.cpp
    affine_formation_test.cpp
  LIBS formbench::control formbench::core)
