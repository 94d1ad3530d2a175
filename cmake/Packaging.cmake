# `cpack -G DEB` in the build folder: formbench_<version>_<arch>.deb installing into /usr
# (the layout of cmake/Install.cmake). The library dependencies (libc6, libstdc++6, Ipopt's
# coinor-libipopt1v5, libyaml-cpp0.7, ...) are read off the binary by dpkg-shlibdeps, so they
# follow what is really linked; the figure scripts add python3-matplotlib, python3-numpy and
# python3-yaml (plot_common.py reads YAML with it). docs/packaging.md has the licence, the
# Debian files and what lintian says of the package (tests/install/deb_lintian_test.py).
set(CPACK_PACKAGE_NAME formbench)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY ${PROJECT_DESCRIPTION})
set(CPACK_PACKAGE_DESCRIPTION
    "formbench reproduces and extends 'Solving the Right Problem with Multi-Robot
Formations': it runs experiments (environments x the formation methods FP-AW,
FP, FS, AF x trials) in parallel, writes reproducible result folders with
manifests and relative-cost tables, and ships the paper's configs and
environments, figure scripts, a parameter sweep script and Slurm job scripts.")
set(FORMBENCH_PACKAGE_MAINTAINER "formbench maintainers <maintainers@users.noreply.formbench.example>"
    CACHE STRING "Maintainer field of the Debian package")
set(CPACK_PACKAGE_CONTACT ${FORMBENCH_PACKAGE_MAINTAINER})
# The licence (LICENSE, BSD-3-Clause): the file for the generators that show one, its SPDX name
# for those with a field (RPM); a .deb carries it in its copyright file (below).
set(FORMBENCH_LICENSE BSD-3-Clause)
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_RPM_PACKAGE_LICENSE ${FORMBENCH_LICENSE})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)  # the build keeps debug info; the package does not need it
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-matplotlib, python3-numpy, python3-yaml")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "bash-completion, slurm-client")
# Directories 0755 whatever the umask of the machine that packs (lintian: non-standard-dir-perm).
set(CPACK_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS
    OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

# The Debian documentation files, in share/doc/formbench of every install and of the .deb:
# - copyright, machine-readable (DEP-5), from cmake/debian/copyright.in with the licence terms
#   of LICENSE (kept in one place) and the third-party notices of the code compiled in;
# - changelog.gz, the Debian changelog (cmake/debian/changelog.in). formbench's version has no
#   Debian revision, which makes the package native, and a native package's changelog is
#   changelog.gz (Debian Policy 12.7; lintian asks for that name, not changelog.Debian.gz).
set(formbench_debian_dir ${PROJECT_BINARY_DIR}/debian)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/LICENSE)
file(READ ${PROJECT_SOURCE_DIR}/LICENSE formbench_license)
string(FIND "${formbench_license}" "Redistribution and use" formbench_terms_start)
if(formbench_terms_start LESS 0)
  message(FATAL_ERROR "LICENSE: no 'Redistribution and use' paragraph: is it still BSD-3-Clause?")
endif()
string(SUBSTRING "${formbench_license}" ${formbench_terms_start} -1 formbench_terms)
string(STRIP "${formbench_terms}" formbench_terms)
# DEP-5 continuation lines: one leading space, an empty line as " ."
string(REPLACE "\n\n" "\n.\n" formbench_terms "${formbench_terms}")
string(REPLACE "\n" "\n " FORMBENCH_LICENSE_TERMS " ${formbench_terms}")
configure_file(${CMAKE_CURRENT_LIST_DIR}/debian/copyright.in ${formbench_debian_dir}/copyright @ONLY)

configure_file(${CMAKE_CURRENT_LIST_DIR}/debian/changelog.in ${formbench_debian_dir}/changelog @ONLY)
file(STRINGS ${formbench_debian_dir}/changelog formbench_changelog_top LIMIT_COUNT 1)
if(NOT formbench_changelog_top MATCHES "^formbench \\(${PROJECT_VERSION}\\) ")
  message(FATAL_ERROR "cmake/debian/changelog.in: its first entry is '${formbench_changelog_top}', "
                      "not version ${PROJECT_VERSION} of project(): add an entry for this version")
endif()
find_program(FORMBENCH_GZIP gzip REQUIRED)
execute_process(COMMAND ${FORMBENCH_GZIP} -9 -n -c ${formbench_debian_dir}/changelog
                OUTPUT_FILE ${formbench_debian_dir}/changelog.gz RESULT_VARIABLE formbench_gzip_rc)
if(NOT formbench_gzip_rc EQUAL 0)
  message(FATAL_ERROR "gzip of the Debian changelog exited ${formbench_gzip_rc}")
endif()
install(FILES ${formbench_debian_dir}/copyright ${formbench_debian_dir}/changelog.gz
        DESTINATION ${CMAKE_INSTALL_DOCDIR})
include(CPack)
