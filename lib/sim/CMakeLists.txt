# formbench::sim: the Robotarium-faithful simulator (v1 constants, wheel saturation, look-ahead
# maps, safety counters), the waypoint leader, and the single-integrator barrier certificate.
add_library(formbench_sim
  src/robotarium_constants.cpp
  src/unicycle.cpp
  src/lookahead.cpp
  src/safety_monitor.cpp
  src/unicycle_sim.cpp
  src/si_position_controller.cpp
  src/waypoint_leader.cpp
  src/projection_qp.cpp
  src/barrier_certificate.cpp)
add_library(formbench::sim ALIAS formbench_sim)
target_include_directories(formbench_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(formbench_sim PUBLIC formbench::scene formbench::qp)
