add_library(formbench_methods
  src/certificate_stage.cpp
  src/method_config.cpp
  src/method_registry.cpp
  src/planning_method.cpp
  src/shape_method.cpp
  src/trial_result.cpp
  src/trial_settings.cpp
  src/trial.cpp)
add_library(formbench::methods ALIAS formbench_methods)
target_include_directories(formbench_methods PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(formbench_methods PUBLIC formbench::planner formbench::control formbench::sim
                                               formbench::costs formbench::scene formbench::core)
