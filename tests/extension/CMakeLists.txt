# The extension test: a true cost and a method kind that exist only here, each one file with its
# registration line, linked into a copy of the formbench command line and run end to end.
add_executable(formbench_extended ${CMAKE_SOURCE_DIR}/apps/formbench/main.cpp
                                  spread_true_cost.cpp follow_method.cpp)
target_link_libraries(formbench_extended PRIVATE formbench_cli)
# Test code, like formbench_tests' own (tests/CMakeLists.txt): -Og compiles fastest.
target_compile_options(formbench_extended PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-Og>)
add_test(NAME extension_end_to_end
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/extension_test.sh
                 $<TARGET_FILE:formbench_extended> $<TARGET_FILE:formbench> ${CMAKE_SOURCE_DIR})
