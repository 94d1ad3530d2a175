# The figure scripts (scripts/plot_*.py) run end to end on traces and smoke tables that the
# built CLI writes into a temporary folder; each must write a real PNG and refuse bad input
# with exit code 2. Needs Debian's python3-matplotlib, python3-numpy and python3-yaml
# (scripts/setup.sh).
set(FORMBENCH_PLOT_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python 3 with matplotlib, numpy and yaml that runs the figure scripts")
# The repository root from this file's place, so the test works when formbench is a subproject.
get_filename_component(formbench_repo_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
add_test(NAME plot_scripts
         COMMAND ${FORMBENCH_PLOT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/plot_scripts_test.py
                 --formbench $<TARGET_FILE:formbench> --source ${formbench_repo_root})
set_tests_properties(plot_scripts PROPERTIES LABELS scripts TIMEOUT 180)
# scripts/sweep.sh on a 2 x 2 grid (sweep.csv), scripts/plot_sweep.py on it, and plot_costs.py /
# plot_trajectories.py drawing runs of a folder with --from/--run (replayed by the CLI).
add_test(NAME sweep_replay
         COMMAND ${FORMBENCH_PLOT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/sweep_replay_test.py
                 --formbench $<TARGET_FILE:formbench> --source ${formbench_repo_root})
set_tests_properties(sweep_replay PROPERTIES LABELS scripts TIMEOUT 180)
# scripts/rounding_spread.py: the moved scene copies and the per-binary figures.
add_test(NAME rounding_spread
         COMMAND ${FORMBENCH_PLOT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/rounding_spread_test.py
                 --formbench $<TARGET_FILE:formbench> --source ${formbench_repo_root})
set_tests_properties(rounding_spread PROPERTIES LABELS scripts TIMEOUT 180)
# scripts/study.py on a tiny plan: the plan digest in every manifest, shards into one cache equal
# one machine byte for byte, folders of another plan refused, --report-only.
add_test(NAME study_plan
         COMMAND ${FORMBENCH_PLOT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/study_test.py
                 --formbench $<TARGET_FILE:formbench> --source ${formbench_repo_root})
set_tests_properties(study_plan PROPERTIES LABELS scripts TIMEOUT 300)
# scripts/calibrate.py's rule on its --smoke set (two throwaway scenes, 30 steps): FS and AF
# only, every stage in candidates.csv, the choice no farther from the target than today's world.
add_test(NAME calibrate_script
         COMMAND ${FORMBENCH_PLOT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/calibrate_test.py
                 --formbench $<TARGET_FILE:formbench> --source ${formbench_repo_root})
set_tests_properties(calibrate_script PROPERTIES LABELS scripts TIMEOUT 180)
# The calibrated world's method files, study configs and scenes are exactly what
# results/calibration/round2/choice.json says, on top of the shipped files (no drift).
add_test(NAME calibrated_world
         COMMAND ${FORMBENCH_PLOT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/calibrated_world_test.py
                 --formbench $<TARGET_FILE:formbench> --source ${formbench_repo_root})
set_tests_properties(calibrated_world PROPERTIES LABELS scripts TIMEOUT 120)
