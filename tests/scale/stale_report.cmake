# A new results file never sits beside the previous run's report: a run with --no-report over
# an earlier run's results removes its .html and .json before it commits anything.
include(${CMAKE_CURRENT_LIST_DIR}/scale_common.cmake)
set(run ${EGLIDER} run ${CAMPAIGN} --samples 500 --chunk-samples ${CHUNK} --threads 2 --quiet
    --out ${OUT}/results.h5)
run_eglider(EXPECT 0 COMMAND ${run})
foreach(report results.html results.json)
  if(NOT EXISTS ${OUT}/${report})
    message(FATAL_ERROR "the first run wrote no ${report}")
  endif()
endforeach()
set(ENV{EGLIDER_TEST_KILL_AT} "after_commit:0")
run_eglider(EXPECT killed COMMAND ${run} --seed 8 --no-report)
unset(ENV{EGLIDER_TEST_KILL_AT})
foreach(report results.html results.json)
  if(EXISTS ${OUT}/${report})
    message(FATAL_ERROR "${report} of the previous run still beside the new results")
  endif()
endforeach()
