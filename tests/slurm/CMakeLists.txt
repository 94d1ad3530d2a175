# End-to-end test of scripts/slurm: a real single-node Slurm cluster (slurm-wlm + munge, installed
# when missing and root) runs the smoke experiment as a job array + merge job, and the merged
# tables.csv must equal an unsharded local run byte for byte. ~15 s once the packages are there.
get_filename_component(formbench_root ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
add_test(NAME slurm_array
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:formbench> ${formbench_root})
# The script waits at most ~4 min (install, start-up, 180 s for the jobs); the CTest limit is above
# that so the script's own timeout, which cleans up its daemons, always fires first.
set_tests_properties(slurm_array PROPERTIES LABELS slow TIMEOUT 600)
