# The Slurm test (issue 15): wmr_batch --shard I/N as a job array on a private
# single-node Slurm (tests/cluster/slurm_array.sh; docs/CLUSTER.md). Skips (77)
# when Slurm cannot start here, fails instead with CI=true.
if(NOT WMR_BUILD_APPS)
  return()
endif()
add_test(NAME "slurm: a 4-task job array of wmr_batch --shard I/4 equals the one-machine summary byte for byte"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_array.sh $<TARGET_FILE:wmr_batch>)
set_tests_properties("slurm: a 4-task job array of wmr_batch --shard I/4 equals the one-machine summary byte for byte"
                     PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 400
                                COST 500)  # started first under ctest -j (tests/package.cmake)
