include(Catch)
# One Catch2 main shared by every test executable (compiled once).
add_library(formbench_catch_main STATIC catch_main.cpp)
# Catch2's whole implementation: the slowest source of the build at -O2, and its speed does not
# matter (the tests' own code is -Og, below).
set_source_files_properties(catch_main.cpp PROPERTIES COMPILE_OPTIONS -O0)
target_link_libraries(formbench_catch_main PUBLIC Catch2::Catch2)
target_include_directories(formbench_catch_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})  # source_dir.hpp
target_compile_definitions(formbench_catch_main PUBLIC
  FORMBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  FORMBENCH_BINARY="$<TARGET_FILE:formbench>")

# formbench_add_test(name SOURCES a.cpp b.cpp [LIBS formbench::x] [LABELS slow])
# Adds a folder's Catch2 tests, as CTest entries named `name:<test case>`. They are compiled
# into the one test executable formbench_tests (below): each test executable instantiates
# Eigen's, Catch2's and nlohmann-json's templates again, so ten of them cost the tests' part of
# a cold build about a third more CPU (docs/performance.md, "One test executable, test code at
# -O1"). Each source's file name is its Catch2 tag ([#file], from `-#`), which selects the
# folder's test cases, so file names must be unique across tests/.
function(formbench_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  set(props)
  if(T_LABELS)
    set(props PROPERTIES LABELS "${T_LABELS}")
  endif()
  set(sources)
  set(tags)
  get_property(stems GLOBAL PROPERTY formbench_test_stems)
  foreach(source IN LISTS T_SOURCES)
    get_filename_component(path "${source}" ABSOLUTE)
    get_filename_component(file "${source}" NAME)
    get_filename_component(stem "${source}" NAME_WE)
    if(stem IN_LIST stems OR file MATCHES "\\..*\\.")
      message(FATAL_ERROR "${path}: a test file of this name is already in formbench_tests "
                          "(or the name has two dots); its [#${stem}] tag would select both")
    endif()
    list(APPEND stems "${stem}")
    list(APPEND sources "${path}")
    list(APPEND tags "[#${stem}]")
  endforeach()
  set_property(GLOBAL PROPERTY formbench_test_stems ${stems})
  set_source_files_properties(${sources} DIRECTORY ${CMAKE_CURRENT_FUNCTION_LIST_DIR}
                              PROPERTIES UNITY_GROUP "${FORMBENCH_TEST_UNITY_GROUP}")
  list(JOIN tags "," spec)
  set_property(GLOBAL APPEND PROPERTY formbench_test_sources ${sources})
  set_property(GLOBAL APPEND PROPERTY formbench_test_libs ${T_LIBS})
  set_property(GLOBAL APPEND PROPERTY formbench_test_groups ${name})
  set_property(GLOBAL PROPERTY formbench_test_spec_${name} "${spec}")
  set_property(GLOBAL PROPERTY formbench_test_props_${name} "${props}")
  set_property(GLOBAL PROPERTY formbench_test_dir_${name} "${CMAKE_CURRENT_BINARY_DIR}")
endfunction()

# formbench_add_test_definitions(NAME="value"... [DEPENDS target...]): compile definitions of
# formbench_tests (one executable for every folder), and targets it needs built first.
function(formbench_add_test_definitions)
  cmake_parse_arguments(D "" "" "DEPENDS" ${ARGN})
  set_property(GLOBAL APPEND PROPERTY formbench_test_definitions ${D_UNPARSED_ARGUMENTS})
  set_property(GLOBAL APPEND PROPERTY formbench_test_dependencies ${D_DEPENDS})
endfunction()

# The tests that check a hot path allocates nothing link the counting allocator
# (formbench::allocation_hooks), which replaces malloc as the sanitizers also do: with them it is
# left out, and those tests find it unlinked and say so instead of checking.
set(FORMBENCH_TEST_ALLOCATION_HOOKS formbench::allocation_hooks)
if(FORMBENCH_SANITIZE)
  set(FORMBENCH_TEST_ALLOCATION_HOOKS)
endif()

# formbench_tests compiles as two translation units in a unity build (cmake/BuildSpeed.cmake),
# one per list, of about equal compile time, so both cores have one to the end of a cold build.
set(formbench_test_units_a core scene sim solvers costs planner)
set(formbench_test_units_b control experiment report bench cli)
foreach(FORMBENCH_TEST_UNITY_GROUP a b)
  foreach(unit IN LISTS formbench_test_units_${FORMBENCH_TEST_UNITY_GROUP})
    add_subdirectory(${unit})
  endforeach()
endforeach()
foreach(unit scripts slurm extension ci)
  add_subdirectory(${unit})
endforeach()

get_property(formbench_test_sources GLOBAL PROPERTY formbench_test_sources)
get_property(formbench_test_libs GLOBAL PROPERTY formbench_test_libs)
list(REMOVE_DUPLICATES formbench_test_libs)
add_executable(formbench_tests ${formbench_test_sources})
target_link_libraries(formbench_tests PRIVATE formbench_catch_main ${formbench_test_libs})
target_compile_options(formbench_tests PRIVATE -Wno-psabi)  # gaussian_sums_test.cpp: see lib/costs/CMakeLists.txt
# The tests' own code at -Og in optimised builds: its two translation units compile in about
# 40% less time than at -O2, 20% less than at -O1 and 9% less than at -O0 (which emits more
# code), and the tests run about 6% slower than at -O1 (measured side by side,
# docs/performance.md). The code under test keeps its own flags.
target_compile_options(formbench_tests PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-Og>)
set_target_properties(formbench_tests PROPERTIES UNITY_BUILD_MODE GROUP)
add_dependencies(formbench_tests formbench)  # the cli tests start it
get_property(formbench_test_definitions GLOBAL PROPERTY formbench_test_definitions)
get_property(formbench_test_dependencies GLOBAL PROPERTY formbench_test_dependencies)
target_compile_definitions(formbench_tests PRIVATE ${formbench_test_definitions})
if(formbench_test_dependencies)
  add_dependencies(formbench_tests ${formbench_test_dependencies})
endif()
get_property(formbench_test_groups GLOBAL PROPERTY formbench_test_groups)
foreach(group IN LISTS formbench_test_groups)
  get_property(spec GLOBAL PROPERTY formbench_test_spec_${group})
  get_property(props GLOBAL PROPERTY formbench_test_props_${group})
  get_property(dir GLOBAL PROPERTY formbench_test_dir_${group})
  # -w NoTests: an entry that selects no test case fails instead of passing (a ';' in a test
  # name once split it into two entries that ran nothing).
  catch_discover_tests(formbench_tests TEST_SPEC "-#" "${spec}" TEST_PREFIX "${group}:"
                       EXTRA_ARGS -w NoTests WORKING_DIRECTORY "${dir}" ${props})
endforeach()
add_subdirectory(docs)
add_subdirectory(install)  # install, package, build stamp, completion, tutorial

# formbench_tests precompiles its own header with Catch2 (cmake/BuildSpeed.cmake): a precompiled
# header serves only compiles with the same -O level, and the tests' is -Og.
if(FORMBENCH_PCH)
  target_precompile_headers(formbench_tests PRIVATE
    <catch2/catch.hpp> <Eigen/Dense> <nlohmann/json.hpp> <string> <vector>)
endif()
