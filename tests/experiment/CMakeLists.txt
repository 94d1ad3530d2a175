formbench_add_test(experiment_test SOURCES tables_test.cpp experiment_config_test.cpp LIBS formbench::experiment)
