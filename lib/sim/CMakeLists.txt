# formbench::sim: the Robotarium-faithful simulator (v1 constants, wheel saturation, look-ahead
# maps, safety counters), the waypoint leader, and the single-integrator barrier certificate.
formbench_library(sim
  SOURCES src/robotarium_constants.cpp src/unicycle.cpp src/lookahead.cpp src/safety_monitor.cpp
          src/unicycle_sim.cpp src/si_position_controller.cpp src/waypoint_leader.cpp
          src/projection_qp.cpp src/barrier_certificate.cpp
  DEPENDS formbench::scene formbench::qp)
