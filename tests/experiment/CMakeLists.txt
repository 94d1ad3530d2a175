formbench_add_test(experiment_test SOURCES tables_test.cpp experiment_config_test.cpp run_outputs_test.cpp results_schema_test.cpp folder_lock_test.cpp
                   located_errors_test.cpp records_test.cpp
                   claims_test.cpp runs_table_test.cpp team_size_test.cpp junit_xml_test.cpp LIBS formbench::experiment)
add_test(NAME smoke_regression
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke_regression.sh $<TARGET_FILE:formbench> ${CMAKE_SOURCE_DIR})
