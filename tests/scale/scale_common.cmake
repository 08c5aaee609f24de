# Shared by the scale cases: run eglider, expect an exit code, compare results files.
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
# Open MPI refuses to run as root without these (CI containers run as root).
set(ENV{OMPI_ALLOW_RUN_AS_ROOT} 1)
set(ENV{OMPI_ALLOW_RUN_AS_ROOT_CONFIRM} 1)
set(SAMPLES 3000)
set(CHUNK 256)  # 12 chunks, the last one partial (3000 = 11 x 256 + 184)

# run_eglider(EXPECT <code|killed> [STDERR regex] [STDOUT regex] COMMAND args...)
function(run_eglider)
  cmake_parse_arguments(ARG "" "EXPECT;STDERR;STDOUT" "COMMAND" ${ARGN})
  execute_process(COMMAND ${ARG_COMMAND} RESULT_VARIABLE code OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  set(context "command: ${ARG_COMMAND}\nexit: ${code}\nstdout:\n${out}\nstderr:\n${err}")
  if(ARG_EXPECT STREQUAL "killed")
    if(code MATCHES "^[0-9]+$" AND NOT code EQUAL 137)
      message(FATAL_ERROR "expected the run to be killed\n${context}")
    endif()
  elseif(NOT code STREQUAL ARG_EXPECT)
    message(FATAL_ERROR "expected exit ${ARG_EXPECT}\n${context}")
  endif()
  if(DEFINED ARG_STDERR AND NOT err MATCHES "${ARG_STDERR}")
    message(FATAL_ERROR "stderr does not match '${ARG_STDERR}'\n${context}")
  endif()
  if(DEFINED ARG_STDOUT AND NOT out MATCHES "${ARG_STDOUT}")
    message(FATAL_ERROR "stdout does not match '${ARG_STDOUT}'\n${context}")
  endif()
  set(LAST_STDOUT "${out}" PARENT_SCOPE)
endfunction()

function(require_equal reference file)
  execute_process(COMMAND ${RESULTS_EQUAL} ${reference} ${file} RESULT_VARIABLE code
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "${file} differs from the uninterrupted run ${reference}:\n${out}${err}")
  endif()
endfunction()

# The uninterrupted single-process run every case compares against.
function(reference_run path)
  run_eglider(EXPECT 0 COMMAND ${EGLIDER} run ${CAMPAIGN} --samples ${SAMPLES}
              --chunk-samples ${CHUNK} --threads 2 --no-report --quiet --out ${path})
endfunction()
