# formbench::core: located input errors, strict YAML reading and field lists, seeds, atomic writes,
# checksummed JSON files.
formbench_library(core
  SOURCES src/input_error.cpp src/output_error.cpp src/read_error.cpp src/yaml_reader.cpp src/random.cpp
          src/value_range.cpp src/field_error.cpp
          src/atomic_file.cpp src/sha256.cpp src/checksum.cpp src/schema_version.cpp src/printf_text.cpp
  DEPENDS Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json)

# The counting allocator (formbench/core/allocation_counter.hpp). Its objects replace the C
# allocator's entry points of whatever executable links them, so only the tests that count
# allocations link it, and the formbench binary only when asked (FORMBENCH_BENCH_COUNT_ALLOCATIONS
# in lib/bench). A consumer must link it directly: object files on a link line are always linked
# whole (an archive member defining malloc would only be pulled in by chance).
add_library(formbench_allocation_hooks OBJECT src/allocation_hooks.cpp)
add_library(formbench::allocation_hooks ALIAS formbench_allocation_hooks)
target_include_directories(formbench_allocation_hooks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
