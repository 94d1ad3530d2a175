# The first hour of a user (issue 16): install into a prefix, the Debian package and its Debian
# conventions (lintian), the commit
# stamped at build time, bash completion, and every shell block of docs/tutorial.md. Python 3
# standard library only (plus the figure scripts' matplotlib and numpy), label `install`.
set(FORMBENCH_INSTALL_TEST_PYTHON /usr/bin/python3 CACHE FILEPATH "Python 3 that runs tests/install")
get_filename_component(formbench_install_source "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
set(common --build ${CMAKE_BINARY_DIR} --source ${formbench_install_source})

add_test(NAME install_prefix
         COMMAND ${FORMBENCH_INSTALL_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/install_test.py ${common}
                 --version ${PROJECT_VERSION})
add_test(NAME deb_package
         COMMAND ${FORMBENCH_INSTALL_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/deb_package_test.py ${common}
                 --version ${PROJECT_VERSION})
# lintian on the .deb (0 errors, 0 warnings), its copyright (DEP-5), changelog and man page.
add_test(NAME deb_lintian
         COMMAND ${FORMBENCH_INSTALL_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/deb_lintian_test.py ${common}
                 --version ${PROJECT_VERSION} --formbench $<TARGET_FILE:formbench>)
add_test(NAME bash_completion
         COMMAND ${FORMBENCH_INSTALL_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/completion_test.py
                 --formbench $<TARGET_FILE:formbench>
                 --completion ${FORMBENCH_COMPLETION_FILE})
add_test(NAME tutorial
         COMMAND ${FORMBENCH_INSTALL_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tutorial_test.py ${common})
# The stamping mechanism of cmake/BuildStamp.cmake on a scratch git repository and a small
# project built with it, plus the real build's wiring (--version and manifests read the stamp).
add_test(NAME build_stamp
         COMMAND ${FORMBENCH_INSTALL_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/build_stamp_test.py ${common}
                 --formbench $<TARGET_FILE:formbench> --generator ${CMAKE_GENERATOR})
set_tests_properties(install_prefix deb_package deb_lintian bash_completion tutorial build_stamp
                     PROPERTIES LABELS install TIMEOUT 300)

# The same on formbench itself: a clone of this checkout, built (target formbench only), committed
# in and rebuilt incrementally. A full build of the libraries (minutes with a warm ccache, ~10 min
# on 2 cores without), hence opt-in: cmake -DFORMBENCH_TEST_CLONE_BUILD=ON, then ctest -L heavy.
option(FORMBENCH_TEST_CLONE_BUILD "Register build_stamp_clone: rebuild a clone of formbench across a commit" OFF)
if(FORMBENCH_TEST_CLONE_BUILD)
  add_test(NAME build_stamp_clone
           COMMAND ${FORMBENCH_INSTALL_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/build_stamp_clone_test.py ${common}
                   --scratch ${CMAKE_CURRENT_BINARY_DIR}/stamp-clone --generator ${CMAKE_GENERATOR}
                   --launcher "${CMAKE_CXX_COMPILER_LAUNCHER}" --build-type ${CMAKE_BUILD_TYPE})
  set_tests_properties(build_stamp_clone PROPERTIES LABELS "install;heavy" TIMEOUT 1800)
endif()
