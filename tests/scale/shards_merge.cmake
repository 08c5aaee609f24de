# --shard I/N runs and eglider merge: the merged file equals the single-process run; a gap, an
# overlap or a shard of another run is refused with exit 2 before anything is written.
include(${CMAKE_CURRENT_LIST_DIR}/scale_common.cmake)
reference_run(${OUT}/reference.h5)
set(run ${EGLIDER} run ${CAMPAIGN} --samples ${SAMPLES} --chunk-samples ${CHUNK} --threads 2
    --no-report --quiet)
foreach(shard 0/3 1/3 2/3 0/2 1/2)
  string(REPLACE "/" "of" name ${shard})
  run_eglider(EXPECT 0 COMMAND ${run} --shard ${shard} --out ${OUT}/shard_${name}.h5)
endforeach()
run_eglider(EXPECT 0 STDOUT "merged    3 shards, 3000 samples"
            COMMAND ${EGLIDER} merge ${OUT}/shard_2of3.h5 ${OUT}/shard_0of3.h5
                    ${OUT}/shard_1of3.h5 --out ${OUT}/merged3.h5)
require_equal(${OUT}/reference.h5 ${OUT}/merged3.h5)
run_eglider(EXPECT 0 COMMAND ${EGLIDER} merge ${OUT}/shard_0of2.h5 ${OUT}/shard_1of2.h5
                             --out ${OUT}/merged2.h5)
require_equal(${OUT}/reference.h5 ${OUT}/merged2.h5)
# 0/3 holds 0-999, 2/3 2000-2999, 1/2 1500-2999.
run_eglider(EXPECT 2 STDERR "shards leave samples 1000 to 1999 out"
            COMMAND ${EGLIDER} merge ${OUT}/shard_0of3.h5 ${OUT}/shard_2of3.h5 --out ${OUT}/gap.h5)
run_eglider(EXPECT 2 STDERR "shards leave samples 2000 to 2999 out"
            COMMAND ${EGLIDER} merge ${OUT}/shard_0of3.h5 ${OUT}/shard_1of3.h5 --out ${OUT}/end.h5)
run_eglider(EXPECT 2 STDERR "overlaps .* at samples 1500 to 1999"
            COMMAND ${EGLIDER} merge ${OUT}/shard_0of3.h5 ${OUT}/shard_1of3.h5
                    ${OUT}/shard_1of2.h5 --out ${OUT}/overlap.h5)
run_eglider(EXPECT 0 COMMAND ${run} --shard 2/3 --seed 8 --out ${OUT}/other_seed.h5)
run_eglider(EXPECT 2 STDERR "another run than .*seed 8 against 7"
            COMMAND ${EGLIDER} merge ${OUT}/shard_0of3.h5 ${OUT}/shard_1of3.h5
                    ${OUT}/other_seed.h5 --out ${OUT}/mixed.h5)
foreach(refused gap end overlap mixed)
  if(EXISTS ${OUT}/${refused}.h5 OR EXISTS ${OUT}/${refused}.h5.partial)
    message(FATAL_ERROR "a refused merge left ${OUT}/${refused}.h5")
  endif()
endforeach()
