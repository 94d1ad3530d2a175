# libFuzzer target for the scene, method and experiment loaders (scripts/fuzz.sh).
# Configure with clang: -DFORMBENCH_FUZZ=ON -DFORMBENCH_SANITIZE=ON -DFORMBENCH_TESTS=OFF
#                       -DCMAKE_CXX_COMPILER=clang++
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FORMBENCH_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
if(NOT FORMBENCH_SANITIZE)
  message(WARNING "fuzzing without -DFORMBENCH_SANITIZE=ON finds crashes only, not memory errors or UB")
endif()

# Coverage feedback needs the libraries instrumented, not only the target.
foreach(unit core qp ipopt scene sim costs planner control methods experiment)
  target_compile_options(formbench_${unit} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

add_executable(loaders_fuzz loaders_fuzz.cpp)
target_compile_options(loaders_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(loaders_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(loaders_fuzz PRIVATE formbench::experiment formbench::methods formbench::scene formbench::core)
target_compile_definitions(loaders_fuzz PRIVATE FORMBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
