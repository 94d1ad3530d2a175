add_library(formbench_experiment
  src/run_record.cpp
  src/tables.cpp
  src/runs_table.cpp
  src/claim_kinds.cpp
  src/bootstrap.cpp
  src/claims.cpp
  src/compare.cpp
  src/batch_runner.cpp
  src/experiment_config.cpp
  src/output_folder.cpp
  src/folder_lock.cpp
  src/trial_runner.cpp)
add_library(formbench::experiment ALIAS formbench_experiment)
target_include_directories(formbench_experiment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(formbench_experiment PUBLIC formbench::methods formbench::core Threads::Threads)
formbench_add_build_stamp(formbench_experiment)  # formbench_version(), formbench_git_commit()
