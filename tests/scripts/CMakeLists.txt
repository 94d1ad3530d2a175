# The figure scripts (scripts/plot_*.py) run end to end on traces and smoke tables that the
# built CLI writes into a temporary folder; each must write a real PNG and refuse bad input
# with exit code 2. Needs Debian's python3-matplotlib, python3-numpy and python3-yaml
# (scripts/setup.sh).
set(FORMBENCH_PLOT_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python 3 with matplotlib, numpy and yaml that runs the figure scripts")
# The repository root from this file's place, so the test works when formbench is a subproject.
get_filename_component(formbench_repo_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)

# formbench_script_test(NAME SCRIPT TIMEOUT): the test SCRIPT of this folder, run with the figure
# scripts' Python on the built CLI and this repository (--formbench, --source), label `scripts`.
function(formbench_script_test name script timeout)
  add_test(NAME ${name}
           COMMAND ${FORMBENCH_PLOT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${script}
                   --formbench $<TARGET_FILE:formbench> --source ${formbench_repo_root})
  set_tests_properties(${name} PROPERTIES LABELS scripts TIMEOUT ${timeout})
endfunction()

formbench_script_test(plot_scripts plot_scripts_test.py 180)
# scripts/sweep.sh on a 2 x 2 grid (sweep.csv), scripts/plot_sweep.py on it, and plot_costs.py /
# plot_trajectories.py drawing runs of a folder with --from/--run (replayed by the CLI).
formbench_script_test(sweep_replay sweep_replay_test.py 180)
# scripts/rounding_spread.py: the moved scene copies and the per-binary figures.
formbench_script_test(rounding_spread rounding_spread_test.py 180)
# scripts/study.py on a tiny plan: the plan digest in every manifest, shards into one cache equal
# one machine byte for byte, folders of another plan refused, --report-only.
formbench_script_test(study_plan study_test.py 300)
# scripts/calibrate.py's rule on its --smoke set (two throwaway scenes, 30 steps): FS and AF
# only, every stage in candidates.csv, the choice no farther from the target than today's world.
formbench_script_test(calibrate_script calibrate_test.py 180)
# The calibrated world's method files, study configs and scenes are exactly what
# results/calibration/round2/choice.json says, on top of the shipped files (no drift).
formbench_script_test(calibrated_world calibrated_world_test.py 120)
