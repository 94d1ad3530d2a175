# formbench::experiment: experiment files, run enumeration, the batch, output folders, tables,
# claims.
formbench_library(experiment
  DEPENDS formbench::methods formbench::core Threads::Threads)
formbench_add_build_stamp(formbench_experiment)  # formbench_version(), formbench_git_commit()
# Orchestration, not a trial's inner loop: at -O1 it compiles in a quarter less time, and the
# paper experiment's records, tables, claims and traces are byte-identical to -O2's, no slower
# (docs/performance.md). Only in RelWithDebInfo, the build of ./scripts/test and
# ./scripts/reproduce; Release (scripts/bench) and the libraries a trial runs in keep their flags.
target_compile_options(formbench_experiment PRIVATE $<$<CONFIG:RelWithDebInfo>:-O1>)
