cmake_minimum_required(VERSION 3.24)  # 3.24: $<LINK_LIBRARY:WHOLE_ARCHIVE> (cmake/FormbenchLibrary.cmake)
project(formbench VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "batch experiment runner for multi-robot formation planning")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
# Keep assertions on in optimised builds: a wrong index must fail loudly, not skew a table.
string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_RELWITHDEBINFO "${CMAKE_CXX_FLAGS_RELWITHDEBINFO}")
string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")

option(FORMBENCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FORMBENCH_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(FORMBENCH_TESTS "Build the tests" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(FORMBENCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/Dependencies.cmake)
include(cmake/BuildSpeed.cmake)  # FORMBENCH_DEBUG_INFO, FORMBENCH_UNITY, FORMBENCH_PCH

# Version and git commit of manifests and --version, stamped on every build.
include(cmake/BuildStamp.cmake)

# Libraries in dependency order; one target per concern (docs/architecture.md).
include(cmake/FormbenchLibrary.cmake)
foreach(unit core solvers scene sim costs planner control methods experiment report bench)
  add_subdirectory(lib/${unit})
endforeach()

add_subdirectory(apps/formbench)
# The libraries and the CLI reuse one precompiled header, or build their own when they set their
# own -O level (cmake/BuildSpeed.cmake).
get_property(formbench_source_dirs DIRECTORY PROPERTY SUBDIRECTORIES)
formbench_precompile_headers(formbench_core DIRECTORIES ${formbench_source_dirs}
  HEADERS <Eigen/Dense> <nlohmann/json.hpp> <yaml-cpp/yaml.h> <string> <vector>)

include(cmake/ManPage.cmake)   # formbench(1), from the CLI's help
include(cmake/Completion.cmake)  # the bash completion, from `formbench completion bash`
include(cmake/Install.cmake)
include(cmake/Packaging.cmake)

if(FORMBENCH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FORMBENCH_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
