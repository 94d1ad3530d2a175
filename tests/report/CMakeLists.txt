formbench_add_test(report_test SOURCES report_test.cpp LIBS formbench::report)
# The page in a real browser: headless Chromium (Debian's chromium-headless-shell, installed by
# scripts/setup.sh) driven over the DevTools pipe. Without Chromium the test fails and says so.
set(FORMBENCH_REPORT_TEST_PYTHON /usr/bin/python3 CACHE FILEPATH "Python 3 that runs tests/report")
get_filename_component(formbench_report_source "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
add_test(NAME report_browser
         COMMAND ${FORMBENCH_REPORT_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.py
                 --formbench $<TARGET_FILE:formbench> --source ${formbench_report_source})
set_tests_properties(report_browser PROPERTIES LABELS cli TIMEOUT 180)
