# One bounded fuzz run for ctest, with the options every run shares (libfuzzer.options). MODE
# mutate: FUZZER on a fresh working corpus seeded from SEEDS for SECONDS (and at most 200000
# inputs); MODE seeds: every seed once, no mutation. Any crash,
# hang (-timeout), leak or over-limit allocation makes libFuzzer exit non-zero; the reproducer is
# left in ARTEFACTS.
foreach(var FUZZER SEEDS WORK ARTEFACTS SECONDS MODE OPTIONS_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_smoke.cmake: ${var} not set")
  endif()
endforeach()
# New inputs go to the first corpus directory: a fresh one, so the seeds stay as generated.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK} ${ARTEFACTS})
file(STRINGS ${OPTIONS_DIR}/libfuzzer.options options)
set(ENV{LSAN_OPTIONS} "suppressions=${OPTIONS_DIR}/lsan.supp:print_suppressions=0")
set(ENV{UBSAN_OPTIONS} "print_stacktrace=1")
set(ENV{ASAN_OPTIONS} "allocator_may_return_null=1")  # as scripts/fuzz.sh: HDF5 checks for null
if(MODE STREQUAL "seeds")
  set(bounds -runs=0)
else()
  set(bounds -max_total_time=${SECONDS} -runs=200000)
endif()
execute_process(COMMAND ${FUZZER} ${options} ${bounds}
                        -artifact_prefix=${ARTEFACTS}/ ${WORK} ${SEEDS}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
string(REGEX MATCH "stat::number_of_executed_units: *[0-9]+" executed "${out}")
message("${FUZZER}: ${executed}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fuzzer failed (exit ${rc}); reproducer in ${ARTEFACTS}\n${out}")
endif()
