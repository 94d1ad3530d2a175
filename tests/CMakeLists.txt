include(Catch)
# One Catch2 main shared by every test executable (compiled once).
add_library(formbench_catch_main STATIC catch_main.cpp)
target_link_libraries(formbench_catch_main PUBLIC Catch2::Catch2)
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
