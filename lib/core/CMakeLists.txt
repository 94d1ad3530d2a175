add_library(formbench_core
  src/input_error.cpp
  src/output_error.cpp
  src/yaml_reader.cpp
  src/random.cpp
  src/atomic_file.cpp)
add_library(formbench::core ALIAS formbench_core)
target_include_directories(formbench_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(formbench_core PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json)
