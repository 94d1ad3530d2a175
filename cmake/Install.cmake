# `cmake --install build --prefix P` (and the Debian package, which installs into /usr):
#   P/bin/formbench                                    the CLI (apps/formbench/CMakeLists.txt)
#   P/share/formbench/configs, P/share/formbench/environments
#                                                      the shipped experiments, methods and scenes,
#                                                      side by side as in the checkout so their
#                                                      relative paths (../environments/...) resolve
#   P/share/formbench/scripts                          figure scripts, sweep.sh, slurm/; sweep.sh and
#                                                      slurm/submit.sh fall back to P/bin/formbench
#   P/share/bash-completion/completions/formbench      bash completion (loaded on demand)
#   P/share/doc/formbench                              README.md, tutorial.md
include(GNUInstallDirs)
set(FORMBENCH_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/formbench)

# Whole folders, so files added later (configs/claims/, new scenes) ship without a rule each.
install(DIRECTORY configs environments DESTINATION ${FORMBENCH_INSTALL_DATADIR})
install(PROGRAMS scripts/plot_common.py scripts/plot_costs.py scripts/plot_tables.py
                 scripts/plot_trajectories.py scripts/plot_sweep.py scripts/sweep.sh
        DESTINATION ${FORMBENCH_INSTALL_DATADIR}/scripts)
install(DIRECTORY scripts/slurm DESTINATION ${FORMBENCH_INSTALL_DATADIR}/scripts USE_SOURCE_PERMISSIONS)
install(FILES apps/formbench/formbench-completion.bash RENAME formbench
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
install(FILES README.md docs/tutorial.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
