formbench_add_test(sim_test
  SOURCES golden_test.cpp unicycle_test.cpp safety_monitor_test.cpp waypoint_leader_test.cpp
          projection_qp_test.cpp barrier_certificate_test.cpp
  LIBS formbench::sim formbench::ipopt formbench::core)
