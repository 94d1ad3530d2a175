# Reliability tests through the real CLI (docs/reliability.md): bad inputs, faults inside
# a run, interruption and resume, output safety. They start FORMBENCH_BINARY as a child process.
formbench_add_test(cli_test
  SOURCES cli_process.cpp bad_inputs_test.cpp faults_test.cpp interruption_test.cpp output_safety_test.cpp
          list_overrides_test.cpp folder_lock_cli_test.cpp output_errors_test.cpp dry_run_test.cpp
          replay_test.cpp
          claims_cli_test.cpp world_options_test.cpp io_faults_test.cpp checksum_cli_test.cpp kill_soak_test.cpp
          shared_cache_test.cpp checkout_independence_test.cpp completion_script_test.cpp
  LIBS nlohmann_json::nlohmann_json formbench::core formbench_cli
  LABELS cli)

# The I/O fault test (io_faults_test.cpp) fails the n-th open, write, fsync, rename, mkdir or read
# of a formbench process through libfiu's POSIX wrappers (Debian's libfiu-dev, fiu-utils) and the
# counting helper io_fault_preload.cpp. Without libfiu the test fails and says what to install.
pkg_check_modules(LIBFIU QUIET libfiu)
find_file(FORMBENCH_FIU_POSIX_PRELOAD fiu_posix_preload.so PATHS /usr/lib/fiu /usr/local/lib/fiu
          PATH_SUFFIXES "" NO_DEFAULT_PATH)
if(LIBFIU_FOUND AND FORMBENCH_FIU_POSIX_PRELOAD)
  add_library(formbench_io_fault_preload MODULE io_fault_preload.cpp)
  target_include_directories(formbench_io_fault_preload PRIVATE ${LIBFIU_INCLUDE_DIRS})
  target_link_libraries(formbench_io_fault_preload PRIVATE ${LIBFIU_LINK_LIBRARIES} ${CMAKE_DL_LIBS})
  set_target_properties(formbench_io_fault_preload PROPERTIES UNITY_BUILD OFF)
  formbench_add_test_definitions(
    FORMBENCH_IO_FAULT_PRELOAD="$<TARGET_FILE:formbench_io_fault_preload>:${FORMBENCH_FIU_POSIX_PRELOAD}"
    DEPENDS formbench_io_fault_preload)
else()
  formbench_add_test_definitions(FORMBENCH_IO_FAULT_PRELOAD="")
endif()
