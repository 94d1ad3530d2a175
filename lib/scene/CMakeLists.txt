add_library(formbench_scene src/scene.cpp src/scene_io.cpp src/scene_generator.cpp src/formation_layout.cpp)
add_library(formbench::scene ALIAS formbench_scene)
target_include_directories(formbench_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(formbench_scene PUBLIC formbench::core)
