# The man page formbench(1), made from the built CLI's own help at build time by help2man
# (Debian's help2man; cmake/write_man_page.cmake says how), so it cannot fall behind the CLI.
# Installed as share/man/man1/formbench.1.gz (cmake/Install.cmake) and so in the .deb.
# FORMBENCH_MAN_PAGE=OFF builds without it (and without help2man); the install then has no page.
option(FORMBENCH_MAN_PAGE "Generate the man page with help2man at build time" ON)
if(FORMBENCH_MAN_PAGE)
  find_program(FORMBENCH_HELP2MAN help2man)
  find_program(FORMBENCH_GZIP gzip REQUIRED)
  if(NOT FORMBENCH_HELP2MAN)
    message(FATAL_ERROR "help2man not found: the man page is generated with it. Install it "
                        "(Debian: apt-get install help2man; scripts/setup.sh does) or configure "
                        "with -DFORMBENCH_MAN_PAGE=OFF")
  endif()
  set(FORMBENCH_MAN_PAGE_FILE ${PROJECT_BINARY_DIR}/man/formbench.1.gz)
  set(formbench_man_include ${PROJECT_SOURCE_DIR}/apps/formbench/formbench.h2m)
  add_custom_command(
    OUTPUT ${FORMBENCH_MAN_PAGE_FILE}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/man
    COMMAND ${CMAKE_COMMAND} -DFORMBENCH=$<TARGET_FILE:formbench> -DHELP2MAN=${FORMBENCH_HELP2MAN}
            -DGZIP=${FORMBENCH_GZIP} -DVERSION=${PROJECT_VERSION} "-DSUMMARY=${PROJECT_DESCRIPTION}"
            -DINCLUDE=${formbench_man_include} -DOUTPUT=${FORMBENCH_MAN_PAGE_FILE}
            -P ${CMAKE_CURRENT_LIST_DIR}/write_man_page.cmake
    DEPENDS formbench ${formbench_man_include} ${CMAKE_CURRENT_LIST_DIR}/write_man_page.cmake
    COMMENT "Generating the man page formbench.1.gz (help2man)"
    VERBATIM)
  add_custom_target(formbench_man_page ALL DEPENDS ${FORMBENCH_MAN_PAGE_FILE})
endif()
