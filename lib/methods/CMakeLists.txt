# formbench::methods: the method registry and kinds, method files, the closed-loop trial.
formbench_library(methods
  SOURCES src/certificate_stage.cpp src/method_config.cpp src/method_registry.cpp
          src/planning_method.cpp src/shape_method.cpp src/trial_result.cpp
          src/trial.cpp
  DEPENDS formbench::planner formbench::control formbench::sim formbench::costs formbench::scene
          formbench::core)
target_include_directories(formbench_methods PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
