formbench_add_test(core_test SOURCES yaml_reader_test.cpp random_test.cpp atomic_file_test.cpp checksum_test.cpp parallel_for_test.cpp
                             enum_names_test.cpp LIBS formbench::core)
