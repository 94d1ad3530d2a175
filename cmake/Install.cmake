# `cmake --install build --prefix P` (and the Debian package, which installs into /usr):
#   P/bin/formbench                                    the CLI (apps/formbench/CMakeLists.txt)
#   P/share/formbench/configs, P/share/formbench/environments
#                                                      the shipped experiments, methods, claims
#                                                      (configs/claims/) and scenes,
#                                                      side by side as in the checkout so their
#                                                      relative paths (../environments/...) resolve
#   P/share/formbench/scripts                          figure scripts, sweep.sh, slurm/; sweep.sh and
#                                                      slurm/submit.sh fall back to P/bin/formbench
#   P/share/bash-completion/completions/formbench      bash completion (loaded on demand), made at
#                                                      build time (cmake/Completion.cmake)
#   P/share/man/man1/formbench.1.gz                    the man page (cmake/ManPage.cmake)
#   P/share/doc/formbench                              README.md, tutorial.md; copyright (the licence
#                                                      and third-party notices) and changelog.gz
#                                                      (cmake/Packaging.cmake)
include(GNUInstallDirs)
set(FORMBENCH_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/formbench)
# The binary finds its shipped files (the default claims file of `formbench claims`) there,
# relative to PREFIX/bin, else in the source tree it was built from (apps/formbench/shipped_data.cpp).
target_compile_definitions(formbench_cli PRIVATE FORMBENCH_INSTALL_DATADIR="${FORMBENCH_INSTALL_DATADIR}"
                                                 FORMBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Whole folders, so files added later (configs/claims/, new scenes) ship without a rule each.
install(DIRECTORY configs environments DESTINATION ${FORMBENCH_INSTALL_DATADIR})
install(PROGRAMS scripts/plot_costs.py scripts/plot_tables.py
                 scripts/plot_trajectories.py scripts/plot_sweep.py scripts/sweep.sh
        DESTINATION ${FORMBENCH_INSTALL_DATADIR}/scripts)
# The scripts' shared module: imported, never run, so not executable.
install(FILES scripts/plot_common.py DESTINATION ${FORMBENCH_INSTALL_DATADIR}/scripts)
install(DIRECTORY scripts/slurm DESTINATION ${FORMBENCH_INSTALL_DATADIR}/scripts USE_SOURCE_PERMISSIONS)
install(FILES ${FORMBENCH_COMPLETION_FILE} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
install(FILES README.md docs/tutorial.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
if(FORMBENCH_MAN_PAGE)
  install(FILES ${FORMBENCH_MAN_PAGE_FILE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()
