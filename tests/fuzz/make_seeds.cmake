# Writes the seed corpus of every fuzz target into CORPUS_DIR/<target>: the shipped campaigns and
# CSV copied from SOURCE_DIR, small HDF5 files written by EGLIDER (a native field file, a results
# file of 20 samples) and openPMD files by OPENPMD_SEED. Generated at test time, never committed.
foreach(var EGLIDER OPENPMD_SEED SOURCE_DIR CORPUS_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "make_seeds.cmake: ${var} not set")
  endif()
endforeach()
file(REMOVE_RECURSE ${CORPUS_DIR})
# The structured targets start from the empty input (a valid file): their seed folders stay empty.
foreach(target campaign native_field openpmd csv_field results native_field_structured
               openpmd_structured results_structured)
  file(MAKE_DIRECTORY ${CORPUS_DIR}/${target})
endforeach()

file(GLOB campaigns ${SOURCE_DIR}/campaigns/*.toml ${SOURCE_DIR}/tests/cli/data/*.toml)
file(COPY ${campaigns} DESTINATION ${CORPUS_DIR}/campaign)
file(COPY ${SOURCE_DIR}/tests/cli/data/small_field.csv DESTINATION ${CORPUS_DIR}/csv_field)

function(run_tool)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "seed generation failed: ${ARGN}\n${out}")
  endif()
endfunction()

# A 4 x 3 x 3 grid: small seeds keep every mutation cheap to parse.
run_tool(${EGLIDER} field generate --model linear --grid full --extent 20,26,-2,2,-2,2
         --spacing 2 --out ${CORPUS_DIR}/native_field/linear.h5)
run_tool(${EGLIDER} run tests/cli/data/minimal.toml --backend cpu --samples 20 --threads 1
         --quiet --no-report --out ${CORPUS_DIR}/results/minimal.h5)
run_tool(${OPENPMD_SEED} ${CORPUS_DIR}/openpmd)
message("seeds written to ${CORPUS_DIR}")
