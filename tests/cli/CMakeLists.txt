# Reliability tests through the real CLI (docs/reliability.md): bad inputs, faults inside
# a run, interruption and resume, output safety. They start FORMBENCH_BINARY as a child process.
formbench_add_test(cli_test
  SOURCES cli_process.cpp bad_inputs_test.cpp faults_test.cpp interruption_test.cpp output_safety_test.cpp
          list_overrides_test.cpp folder_lock_cli_test.cpp output_errors_test.cpp dry_run_test.cpp
          replay_test.cpp
          claims_cli_test.cpp checksum_cli_test.cpp kill_soak_test.cpp
          shared_cache_test.cpp
  LIBS nlohmann_json::nlohmann_json formbench::core
  LABELS cli)

