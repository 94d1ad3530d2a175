# formbench::methods: the method registry and kinds, method files, the closed-loop trial.
formbench_library(methods
  DEPENDS formbench::planner formbench::control formbench::sim formbench::costs formbench::scene
          formbench::core)
target_include_directories(formbench_methods PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
