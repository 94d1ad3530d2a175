# formbench::scene: scenes, scene files (read and written from one field list), the generator.
formbench_library(scene SOURCES src/scene.cpp src/scene_io.cpp src/scene_generator.cpp
                          src/formation_layout.cpp
                  DEPENDS formbench::core)
