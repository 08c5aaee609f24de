# kill -9 at a named point of the commit of chunk 3 (EGLIDER_TEST_KILL_AT: the process sends
# itself SIGKILL there), then --resume: the file equals an uninterrupted run.
include(${CMAKE_CURRENT_LIST_DIR}/scale_common.cmake)
reference_run(${OUT}/reference.h5)
set(run ${EGLIDER} run ${CAMPAIGN} --samples ${SAMPLES} --chunk-samples ${CHUNK} --threads 2
    --no-report --quiet --out ${OUT}/killed.h5)
set(ENV{EGLIDER_TEST_KILL_AT} "${POINT}:3")
run_eglider(EXPECT killed COMMAND ${run})
unset(ENV{EGLIDER_TEST_KILL_AT})

# Chunks 0-2 committed (3 x 256 samples); after_commit has chunk 3's as well.
if(POINT STREQUAL "after_commit")
  set(committed 1024)
else()
  set(committed 768)
endif()
run_eglider(EXPECT 2 STDERR "incomplete results \\(${committed} of 3000 samples committed\\).*--resume"
            COMMAND ${EGLIDER} report ${OUT}/killed.h5)
# Without --resume the incomplete file is not replaced; with another seed it is not resumed.
run_eglider(EXPECT 2 STDERR "an incomplete results file \\(${committed} of 3000 samples committed\\); continue it with --resume or remove it"
            COMMAND ${run})
run_eglider(EXPECT 2 STDERR "holds seed 7, this run has seed 8; pass --seed 7"
            COMMAND ${run} --resume --seed 8)
run_eglider(EXPECT 2 STDERR "holds a run of 3000 samples, this run has 4000"
            COMMAND ${EGLIDER} run ${CAMPAIGN} --samples 4000 --no-report --out ${OUT}/killed.h5
                    --resume)
run_eglider(EXPECT 0 STDOUT "\"resumed_from\": ${committed}," COMMAND ${run} --resume --json)
require_equal(${OUT}/reference.h5 ${OUT}/killed.h5)
