# The JUnit reports of `formbench compare --junit` and `formbench claims --junit` (docs/ci.md)
# against the schema subset tests/ci/junit.xsd, checked with xmllint (Debian's libxml2-utils,
# scripts/setup.sh), which the test requires: without it, it fails and says so.
set(FORMBENCH_CI_TEST_PYTHON /usr/bin/python3 CACHE FILEPATH "Python 3 that runs tests/ci")
get_filename_component(formbench_ci_source "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
add_test(NAME junit_reports
         COMMAND ${FORMBENCH_CI_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/junit_cli_test.py
                 --formbench $<TARGET_FILE:formbench> --source ${formbench_ci_source}
                 --schema ${CMAKE_CURRENT_SOURCE_DIR}/junit.xsd)
set_tests_properties(junit_reports PROPERTIES LABELS cli TIMEOUT 120)
