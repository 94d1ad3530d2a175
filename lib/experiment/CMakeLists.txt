# formbench::experiment: experiment files, run enumeration, the batch, output folders, tables,
# claims.
formbench_library(experiment
  SOURCES src/run_record.cpp src/manifest.cpp src/relative_rule.cpp src/tables.cpp src/runs_table.cpp src/claim_kinds.cpp src/bootstrap.cpp
          src/claims.cpp src/paper_tables.cpp src/paper_comparison.cpp src/compare.cpp src/batch_runner.cpp src/experiment_config.cpp
          src/output_folder.cpp src/folder_lock.cpp src/trial_runner.cpp src/run_cache.cpp
          src/replay.cpp src/junit.cpp src/junit_reports.cpp
  DEPENDS formbench::methods formbench::core Threads::Threads)
formbench_add_build_stamp(formbench_experiment)  # formbench_version(), formbench_git_commit()
# Orchestration, not a trial's inner loop: at -O1 it compiles in a quarter less time, and the
# paper experiment's records, tables, claims and traces are byte-identical to -O2's, no slower
# (docs/performance.md). Only in RelWithDebInfo, the build of ./scripts/test and
# ./scripts/reproduce; Release (scripts/bench) and the libraries a trial runs in keep their flags.
target_compile_options(formbench_experiment PRIVATE $<$<CONFIG:RelWithDebInfo>:-O1>)
