# formbench::control: the formation controllers that turn desired formations into single-integrator
# velocities (Lyapunov formation controller, box shape, stress matrix, affine formation controller).
formbench_library(control
  SOURCES src/speed_limit.cpp src/formation_edges.cpp src/least_squares_edge_solver.cpp
          src/lyapunov_formation_controller.cpp src/box_shape.cpp src/formation_shape.cpp
          src/undirected_graph.cpp
          src/stress_matrix.cpp src/stress_check.cpp src/affine_formation_controller.cpp
          src/eigen_decompositions.cpp
  DEPENDS formbench::scene Eigen3::Eigen)
