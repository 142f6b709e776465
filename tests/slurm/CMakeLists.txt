# The Slurm engine (scripts/slurm/) on a real one-node cluster started by the test itself
# (scripts/slurm/cluster, in a temporary folder, stopped by pid). Skipped (exit 77, reason printed,
# shown by .ci/run) where no cluster can start here: not root, or slurm-wlm/munge missing.
foreach(mode match rerun)
  add_test(NAME Slurm.Smoke_${mode}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_smoke.sh ${mode} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  # One cluster at a time: both tasks of each array already use both cores of a 2-core machine.
  set_tests_properties(Slurm.Smoke_${mode} PROPERTIES LABELS slurm TIMEOUT 900 SKIP_RETURN_CODE 77
                       RESOURCE_LOCK slurm_cluster)
endforeach()
