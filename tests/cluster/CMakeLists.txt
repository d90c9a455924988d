# A real single-node Slurm (munged, slurmctld, slurmd on localhost): job arrays of mvdc sweep and
# stability-map shards and their dependent merge jobs against the single-machine run
# (docs/cluster.md). Skipped (exit 77) with the reason when the daemons cannot run here.
add_test(NAME cluster.slurm_job_array COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:mvdc> ${PROJECT_SOURCE_DIR})
set_tests_properties(cluster.slurm_job_array PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS slurm PROCESSORS 2)
