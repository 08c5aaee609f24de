# Fuzz targets of the loaders of every input eglider reads (docs/fuzzing.md). A normal build only
# registers a skipped test that says how to build them; EGLIDER_FUZZ=ON (a clang build directory
# of its own, `make test` makes one when clang++-14 is found) builds the targets and registers
# one short bounded run per target on its seed corpus, label `fuzz`.
if(NOT EGLIDER_FUZZ)
  add_test(NAME fuzz:targets
           COMMAND ${CMAKE_COMMAND} -E echo
                   "fuzz targets not built in this build directory (EGLIDER_FUZZ=OFF): see docs/fuzzing.md")
  set_tests_properties(fuzz:targets PROPERTIES LABELS fuzz SKIP_REGULAR_EXPRESSION "not built")
  return()
endif()

# The *_structured targets decode the bytes into a well-formed HDF5 file (structured_hdf5.h);
# the others feed the bytes to the loader as they are.
set(EGLIDER_FUZZ_STRUCTURED native_field_structured openpmd_structured results_structured)
set(EGLIDER_FUZZ_TARGETS campaign native_field openpmd csv_field results
                         ${EGLIDER_FUZZ_STRUCTURED})
set(EGLIDER_FUZZ_LIBRARY_campaign eglider_model)
set(EGLIDER_FUZZ_LIBRARY_native_field eglider_fields)
set(EGLIDER_FUZZ_LIBRARY_openpmd eglider_fields)
set(EGLIDER_FUZZ_LIBRARY_csv_field eglider_fields)
set(EGLIDER_FUZZ_LIBRARY_results eglider_outputs)
set(EGLIDER_FUZZ_LIBRARY_native_field_structured eglider_fields)
set(EGLIDER_FUZZ_LIBRARY_openpmd_structured eglider_fields)
set(EGLIDER_FUZZ_LIBRARY_results_structured eglider_outputs)

# The seed corpus is generated, not committed: campaigns and CSV copied from the tree, HDF5
# files written by eglider itself (and openPMD files by eglider_fuzz_openpmd_seed). Seeds can
# come from another build's eglider (the Makefile passes the release build's) to spare building
# the whole command line with sanitizers.
set(EGLIDER_FUZZ_SEED_EGLIDER "" CACHE FILEPATH
    "eglider executable that writes the HDF5 seeds (empty: this build's own)")
if(EGLIDER_FUZZ_SEED_EGLIDER)
  set(seed_eglider ${EGLIDER_FUZZ_SEED_EGLIDER})
else()
  set(seed_eglider $<TARGET_FILE:eglider>)
endif()

add_executable(eglider_fuzz_openpmd_seed openpmd_seed.cpp)
target_link_libraries(eglider_fuzz_openpmd_seed PRIVATE hdf5::hdf5)

add_custom_target(eglider_fuzz)
add_dependencies(eglider_fuzz eglider_fuzz_openpmd_seed)
if(NOT EGLIDER_FUZZ_SEED_EGLIDER)
  add_dependencies(eglider_fuzz eglider)
endif()
foreach(target IN LISTS EGLIDER_FUZZ_TARGETS)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE ${EGLIDER_FUZZ_LIBRARY_${target}})
  if(target IN_LIST EGLIDER_FUZZ_STRUCTURED)
    target_sources(fuzz_${target} PRIVATE structured_hdf5.cpp)
    target_link_libraries(fuzz_${target} PRIVATE hdf5::hdf5)
  endif()
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  add_dependencies(eglider_fuzz fuzz_${target})
endforeach()

set(EGLIDER_FUZZ_DIR ${CMAKE_BINARY_DIR}/fuzz)

add_test(NAME fuzz:seeds
         COMMAND ${CMAKE_COMMAND} -DEGLIDER=${seed_eglider}
                 -DOPENPMD_SEED=$<TARGET_FILE:eglider_fuzz_openpmd_seed>
                 -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DCORPUS_DIR=${EGLIDER_FUZZ_DIR}/seeds
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.cmake)
set_tests_properties(fuzz:seeds PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_seeds)

# A few seconds per target: enough to catch a loader change that crashes on its own shipped
# files or their first mutations; the long runs are scripts/fuzz.sh. The raw-byte HDF5 targets
# only replay their seeds here: their mutants soon reach inputs the HDF5 library loops on, each
# costing the probe's whole time (host/base/hdf5_probe.h, docs/fuzzing.md), so a few seconds of
# mutation would test little. The structured targets write only well-formed files, so they
# mutate (from the empty input, a valid file).
set(EGLIDER_FUZZ_SMOKE_SECONDS 5 CACHE STRING "Seconds per fuzz target in the ctest smoke run")
set(EGLIDER_FUZZ_MUTATE campaign csv_field ${EGLIDER_FUZZ_STRUCTURED})
foreach(target IN LISTS EGLIDER_FUZZ_TARGETS)
  if(target IN_LIST EGLIDER_FUZZ_MUTATE)
    set(mode mutate)
  else()
    set(mode seeds)
  endif()
  add_test(NAME fuzz:${target}
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:fuzz_${target}>
                   -DSEEDS=${EGLIDER_FUZZ_DIR}/seeds/${target}
                   -DWORK=${EGLIDER_FUZZ_DIR}/smoke/${target}
                   -DARTEFACTS=${EGLIDER_FUZZ_DIR}/smoke-artefacts/${target}
                   -DSECONDS=${EGLIDER_FUZZ_SMOKE_SECONDS} -DMODE=${mode} -DOPTIONS_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_smoke.cmake)
  set_tests_properties(fuzz:${target} PROPERTIES LABELS fuzz FIXTURES_REQUIRED fuzz_seeds
                                                 TIMEOUT 120)
endforeach()
