# Tests of the batch runner (issue 3): the plan/shard/summary library
# (src/wmr/tools/batch.cpp, part of wmr::tools) and the wmr_batch CLI.
if(NOT WMR_BUILD_APPS)
  return()
endif()

wmr_unit_test(batch wmr::tools Threads::Threads)

# The CLI: sharded runs concatenate to the unsharded file, jobs do not change
# it, a diverging scenario is a row, bad input is refused with one line.
add_test(NAME "wmr_batch: shards concatenate, jobs, divergence, refusals"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/batch/check_batch.sh $<TARGET_FILE:wmr_batch> $<TARGET_FILE:wmr_sim>)
# One of the longest CLI tests (26 s under ASan): started early under ctest -j.
set_tests_properties("wmr_batch: shards concatenate, jobs, divergence, refusals" PROPERTIES COST 100)
