# The CLI is a thin shell: it parses flags into config structs and calls the library. Its
# commands are a library so that a program with extra registry entries (tests/extension) can
# run the same command line.
add_library(formbench_cli STATIC cli.cpp cmd_env.cpp cmd_trial.cpp cmd_run.cpp cmd_claims.cpp cmd_report.cpp cmd_bench.cpp
            cmd_completion.cpp completion_script.cpp shipped_data.cpp)
target_include_directories(formbench_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(formbench_cli PUBLIC formbench::scene formbench::sim formbench::costs
                      formbench::planner formbench::control formbench::methods formbench::experiment
                      formbench::report formbench::bench CLI11::CLI11)
# Flag parsing and output: -O1 in RelWithDebInfo, like formbench_experiment
# (lib/experiment/CMakeLists.txt).
target_compile_options(formbench_cli PRIVATE $<$<CONFIG:RelWithDebInfo>:-O1>)

add_executable(formbench main.cpp)
# main.cpp includes only run_cli.hpp: reading the precompiled Eigen/json header would cost more
# than the file itself.
set_source_files_properties(main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
target_link_libraries(formbench PRIVATE formbench_cli)
install(TARGETS formbench)  # into P/bin; cmake/Install.cmake has the rest of the layout
