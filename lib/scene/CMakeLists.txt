# formbench::scene: scenes, scene files (read and written from one field list), the generator.
formbench_library(scene
                  DEPENDS formbench::core)
