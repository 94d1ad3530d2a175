# `cpack -G DEB` in the build folder: formbench_<version>_<arch>.deb installing into /usr
# (the layout of cmake/Install.cmake). The library dependencies (libc6, libstdc++6, Ipopt's
# coinor-libipopt1v5, libyaml-cpp0.7, ...) are read off the binary by dpkg-shlibdeps, so they
# follow what is really linked; the figure scripts add python3-matplotlib, python3-numpy and
# python3-yaml (plot_common.py reads YAML with it).
set(CPACK_PACKAGE_NAME formbench)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "batch experiment runner for multi-robot formation planning")
set(CPACK_PACKAGE_DESCRIPTION
    "formbench reproduces and extends 'Solving the Right Problem with Multi-Robot
Formations': it runs experiments (environments x the formation methods FP-AW,
FP, FS, AF x trials) in parallel, writes reproducible result folders with
manifests and relative-cost tables, and ships the paper's configs and
environments, figure scripts, a parameter sweep script and Slurm job scripts.")
set(FORMBENCH_PACKAGE_MAINTAINER "formbench maintainers <maintainers@users.noreply.formbench.example>"
    CACHE STRING "Maintainer field of the Debian package")
set(CPACK_PACKAGE_CONTACT ${FORMBENCH_PACKAGE_MAINTAINER})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)  # the build keeps debug info; the package does not need it
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-matplotlib, python3-numpy, python3-yaml")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "bash-completion, slurm-client")
include(CPack)
