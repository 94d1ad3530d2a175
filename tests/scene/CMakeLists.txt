formbench_add_test(scene_test SOURCES scene_io_test.cpp scene_generator_test.cpp formation_layout_test.cpp LIBS formbench::scene)
