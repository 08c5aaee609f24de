# A real kill -9 from outside (timeout -s KILL) at moments spread over a run, each followed by
# --resume: every finished file equals the uninterrupted run, wherever the kill fell (computing,
# writing, flushing, committing).
include(${CMAKE_CURRENT_LIST_DIR}/scale_common.cmake)
set(SAMPLES 100000)
reference_run(${OUT}/reference.h5)
set(run ${EGLIDER} run ${CAMPAIGN} --samples ${SAMPLES} --chunk-samples ${CHUNK} --threads 2
    --no-report --quiet)
foreach(delay 0.02 0.05 0.09 0.14 0.2 0.27 0.35 0.45)
  set(file ${OUT}/killed_${delay}.h5)
  execute_process(COMMAND timeout -s KILL ${delay} ${run} --out ${file} RESULT_VARIABLE code
                  OUTPUT_QUIET ERROR_QUIET)
  message(STATUS "killed after ${delay} s: exit ${code}")
  # --resume also starts the run when the kill came before the file existed.
  run_eglider(EXPECT 0 COMMAND ${run} --out ${file} --resume)
  require_equal(${OUT}/reference.h5 ${file})
endforeach()
