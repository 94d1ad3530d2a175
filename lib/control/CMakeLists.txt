# formbench::control: the formation controllers that turn desired formations into single-integrator
# velocities (Lyapunov formation controller, box shape, stress matrix, affine formation controller).
formbench_library(control
  DEPENDS formbench::scene Eigen3::Eigen)
