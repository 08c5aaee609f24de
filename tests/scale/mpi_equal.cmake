# mpirun -np 1, 2 and 3: rank 0 hands chunks out and writes one file, identical to the
# single-process run whatever the number of ranks.
include(${CMAKE_CURRENT_LIST_DIR}/scale_common.cmake)
reference_run(${OUT}/reference.h5)
foreach(ranks 1 2 3)
  run_eglider(EXPECT 0 STDOUT "\"ranks\": ${ranks},"
              COMMAND ${MPIEXEC} --oversubscribe -np ${ranks} ${EGLIDER} run ${CAMPAIGN}
                      --samples ${SAMPLES} --chunk-samples ${CHUNK} --threads 1 --no-report
                      --quiet --json --out ${OUT}/ranks_${ranks}.h5)
  require_equal(${OUT}/reference.h5 ${OUT}/ranks_${ranks}.h5)
endforeach()
