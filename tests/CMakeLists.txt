include(Catch)
# One Catch2 main shared by every test executable (compiled once).
add_library(formbench_catch_main STATIC catch_main.cpp)
# Catch2's whole implementation: the slowest source of the build at -O2, and its speed does not
# matter (the tests' own code and the libraries keep the build type's flags).
set_source_files_properties(catch_main.cpp PROPERTIES COMPILE_OPTIONS -O0)
target_link_libraries(formbench_catch_main PUBLIC Catch2::Catch2)
target_include_directories(formbench_catch_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})  # source_dir.hpp
target_compile_definitions(formbench_catch_main PUBLIC
  FORMBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  FORMBENCH_BINARY="$<TARGET_FILE:formbench>")

# formbench_add_test(name SOURCES a.cpp b.cpp LIBS formbench::x [LABELS slow])
function(formbench_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE formbench_catch_main ${T_LIBS})
  add_dependencies(${name} formbench)
  set(props)
  if(T_LABELS)
    set(props PROPERTIES LABELS "${T_LABELS}")
  endif()
  catch_discover_tests(${name} TEST_PREFIX "${name}:" ${props})
endfunction()

# The tests that check a hot path allocates nothing link the counting allocator
# (formbench::allocation_hooks), which replaces malloc as the sanitizers also do: with them it is
# left out, and those tests find it unlinked and say so instead of checking.
set(FORMBENCH_TEST_ALLOCATION_HOOKS formbench::allocation_hooks)
if(FORMBENCH_SANITIZE)
  set(FORMBENCH_TEST_ALLOCATION_HOOKS)
endif()

foreach(unit core scene sim solvers costs planner control experiment bench cli scripts slurm extension)
  add_subdirectory(${unit})
endforeach()
add_subdirectory(docs)
add_subdirectory(install)  # install, package, build stamp, completion, tutorial

# Every test executable reuses one precompiled header with Catch2 (cmake/BuildSpeed.cmake),
# built by an empty source with the tests' flags; catch_main.cpp does not use it, as it must
# define CATCH_CONFIG_MAIN before it includes Catch2.
if(FORMBENCH_PCH)
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp CONTENT "")
  add_library(formbench_test_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp)
  target_link_libraries(formbench_test_pch PRIVATE formbench_catch_main formbench::core)
  get_property(formbench_test_dirs DIRECTORY PROPERTY SUBDIRECTORIES)
  formbench_precompile_headers(formbench_test_pch DIRECTORIES ${formbench_test_dirs}
    HEADERS <catch2/catch.hpp> <Eigen/Dense> <nlohmann/json.hpp> <string> <vector>)
endif()
