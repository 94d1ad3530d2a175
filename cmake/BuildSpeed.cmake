# What makes a cold build (and so a fresh clone's ./scripts/test) fast; figures and how they were
# measured in docs/performance.md ("Build time"). Neither knob changes the machine code of the
# libraries or the binary: results are byte-identical whatever they are set to.

# Debug info is most of a cold build's CPU time (Eigen's templates make it huge): `full` is
# CMake's -g, `lines` is -g1 (file:line in backtraces, gdb, perf and sanitizer reports, but no
# variables), `none` is -g0. Applies to the Debug and RelWithDebInfo build types.
set(FORMBENCH_DEBUG_INFO full CACHE STRING "Debug info of Debug/RelWithDebInfo builds: full (-g), lines (-g1) or none (-g0)")
set_property(CACHE FORMBENCH_DEBUG_INFO PROPERTY STRINGS full lines none)
if(FORMBENCH_DEBUG_INFO STREQUAL "lines")
  set(formbench_debug_flag -g1)
elseif(FORMBENCH_DEBUG_INFO STREQUAL "none")
  set(formbench_debug_flag -g0)
elseif(NOT FORMBENCH_DEBUG_INFO STREQUAL "full")
  message(FATAL_ERROR "FORMBENCH_DEBUG_INFO is '${FORMBENCH_DEBUG_INFO}': use full, lines or none")
endif()
if(DEFINED formbench_debug_flag)
  foreach(config DEBUG RELWITHDEBINFO)
    string(REGEX REPLACE "(^| )-g( |$)" "\\1${formbench_debug_flag}\\2"
           CMAKE_CXX_FLAGS_${config} "${CMAKE_CXX_FLAGS_${config}}")
  endforeach()
endif()

# Unity build: each target's sources compiled as one translation unit, so Eigen's, Catch2's and
# nlohmann-json's templates are instantiated and optimised once per target instead of once per
# file (a cold build took about half the CPU time; docs/performance.md, "Build time"). Off by
# default, since an edit then recompiles the whole target; scripts/setup.sh (./scripts/test,
# ./scripts/reproduce) turns it on. Names at file scope must then be unique within a target:
# two files of one library or test executable cannot both define the same helper in an
# anonymous namespace. Sources with their own compile options or definitions stay separate.
option(FORMBENCH_UNITY "Compile each target's sources as one translation unit" OFF)
if(FORMBENCH_UNITY)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 0)  # the whole target: fewest instantiations
  # GCC's garbage collector runs each time its heap doubles from 128 MB; the unity units reach
  # about 2 GB, and collecting on the way cost 3% of a cold build's compile CPU (measured side
  # by side, docs/performance.md). A 4 GB threshold means no collection in these units, for up
  # to 40% more memory per compile (the largest: 2.0 GB, not 1.6 GB). Only where one such
  # compile per core (scripts/setup.sh builds with -j nproc) has 3 GB: more under sanitizers.
  # The machine code is the same (only the recorded command line in the debug info differs).
  cmake_host_system_information(RESULT formbench_memory_mib QUERY TOTAL_PHYSICAL_MEMORY)
  cmake_host_system_information(RESULT formbench_cores QUERY NUMBER_OF_LOGICAL_CORES)
  math(EXPR formbench_memory_needed_mib "3072 * ${formbench_cores}")
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND formbench_memory_mib GREATER_EQUAL formbench_memory_needed_mib)
    add_compile_options(--param=ggc-min-heapsize=4194304)
  endif()
endif()

# Precompiled headers: Eigen, nlohmann-json and yaml-cpp take seconds to parse in every source
# file, Catch2 in every test. The libraries' and the CLI's header is compiled once and reused by
# those that share the same flags (REUSE_FROM); formbench_tests, whose own code is
# compiled at -Og, has its own (tests/CMakeLists.txt). ccache cannot cache a compile that reads a
# precompiled header unless its sloppiness settings say so, so with a ccache launcher the default
# is OFF: warm cache hits beat precompiled headers. Off for the fuzz build (clang refuses a header
# precompiled without the libraries' -fsanitize=fuzzer-no-link).
# A unity build parses the headers once per target anyway, and there loading the 177 MB header
# in each translation unit cost more than it saved (a cold build took 426 s of CPU with it and
# 397 s without, docs/performance.md), so it is off by default there too.
if(CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache" OR FORMBENCH_FUZZ OR FORMBENCH_UNITY)
  set(formbench_pch_default OFF)
else()
  set(formbench_pch_default ON)
endif()
option(FORMBENCH_PCH "Precompile the Eigen, nlohmann-json, yaml-cpp (and Catch2) headers" ${formbench_pch_default})
if(FORMBENCH_FUZZ)
  set(FORMBENCH_PCH OFF)
endif()

# `owner` precompiles HEADERS, and every library and executable defined in one of DIRECTORIES
# (not below them) reuses that header. Called once after those folders are added, so a target
# added there later needs no line of its own.
function(formbench_precompile_headers owner)
  cmake_parse_arguments(P "" "" "DIRECTORIES;HEADERS" ${ARGN})
  if(NOT FORMBENCH_PCH)
    return()
  endif()
  target_precompile_headers(${owner} PRIVATE ${P_HEADERS})
  foreach(dir IN LISTS P_DIRECTORIES)
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(target IN LISTS targets)
      get_target_property(type ${target} TYPE)
      if(target STREQUAL owner OR NOT type MATCHES "^(STATIC_LIBRARY|SHARED_LIBRARY|EXECUTABLE)$")
        continue()
      endif()
      # A target compiled at its own -O level (lib/experiment, apps/formbench) precompiles its
      # own copy: GCC's manual asks for the same -O options when a header is built and used.
      get_target_property(options ${target} COMPILE_OPTIONS)
      if(options MATCHES "-O[0-9gs]")
        target_precompile_headers(${target} PRIVATE ${P_HEADERS})
      else()
        target_precompile_headers(${target} REUSE_FROM ${owner})
      endif()
    endforeach()
  endforeach()
endfunction()
