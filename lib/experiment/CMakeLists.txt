# formbench::experiment: experiment files, run enumeration, the batch, output folders, tables,
# claims.
formbench_library(experiment
  SOURCES src/run_record.cpp src/tables.cpp src/runs_table.cpp src/claim_kinds.cpp src/bootstrap.cpp
          src/claims.cpp src/compare.cpp src/batch_runner.cpp src/experiment_config.cpp
          src/output_folder.cpp src/folder_lock.cpp src/trial_runner.cpp src/run_cache.cpp
          src/replay.cpp
  DEPENDS formbench::methods formbench::core Threads::Threads)
formbench_add_build_stamp(formbench_experiment)  # formbench_version(), formbench_git_commit()
