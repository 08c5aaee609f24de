# Resume under MPI: a single-process run killed after a commit goes on under mpirun -np 2; an
# MPI run whose rank 0 is killed with chunk 5 written but not committed (mpirun takes the job down) goes on under
# -np 3. Both equal the uninterrupted single-process run.
include(${CMAKE_CURRENT_LIST_DIR}/scale_common.cmake)
reference_run(${OUT}/reference.h5)
set(args run ${CAMPAIGN} --samples ${SAMPLES} --chunk-samples ${CHUNK} --threads 1 --no-report
    --quiet)
set(mpirun ${MPIEXEC} --oversubscribe -x EGLIDER_TEST_KILL_AT)

set(ENV{EGLIDER_TEST_KILL_AT} "after_commit:2")
run_eglider(EXPECT killed COMMAND ${EGLIDER} ${args} --out ${OUT}/single_killed.h5)
unset(ENV{EGLIDER_TEST_KILL_AT})
run_eglider(EXPECT 0 STDOUT "\"resumed_from\": 768,"
            COMMAND ${mpirun} -np 2 ${EGLIDER} ${args} --json --resume
                    --out ${OUT}/single_killed.h5)
require_equal(${OUT}/reference.h5 ${OUT}/single_killed.h5)

set(ENV{EGLIDER_TEST_KILL_AT} "before_commit:5")
execute_process(COMMAND ${mpirun} -np 2 ${EGLIDER} ${args} --out ${OUT}/mpi_killed.h5
                RESULT_VARIABLE code OUTPUT_QUIET ERROR_QUIET)
unset(ENV{EGLIDER_TEST_KILL_AT})
if(code EQUAL 0)
  message(FATAL_ERROR "the MPI run whose rank 0 killed itself exited 0")
endif()
run_eglider(EXPECT 0 COMMAND ${mpirun} -np 3 ${EGLIDER} ${args} --resume
                             --out ${OUT}/mpi_killed.h5)
require_equal(${OUT}/reference.h5 ${OUT}/mpi_killed.h5)
