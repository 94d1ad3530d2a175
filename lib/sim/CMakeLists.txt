# formbench::sim: the Robotarium-faithful simulator (v1 constants, wheel saturation, look-ahead
# maps, safety counters), the waypoint leader, and the single-integrator barrier certificate.
formbench_library(sim
  DEPENDS formbench::scene formbench::qp)
