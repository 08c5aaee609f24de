cmake_minimum_required(VERSION 3.24)
# C is enabled because FindHDF5 compiles C test programs.
project(eglider VERSION 0.1.0 DESCRIPTION "GPU Monte Carlo dispersion analyzer for E-Glider hovering"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(EGLIDER_CUDA AUTO CACHE STRING "Build the CUDA backend: AUTO (when nvcc is found), ON or OFF")
set_property(CACHE EGLIDER_CUDA PROPERTY STRINGS AUTO ON OFF)
if(NOT EGLIDER_CUDA MATCHES "^(AUTO|ON|OFF)$")
  message(FATAL_ERROR "EGLIDER_CUDA must be AUTO, ON or OFF (got '${EGLIDER_CUDA}')")
endif()

set(EGLIDER_WITH_CUDA OFF)
if(NOT EGLIDER_CUDA STREQUAL "OFF")
  include(CheckLanguage)
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
      set(CMAKE_CUDA_ARCHITECTURES 90)  # H100; override with -DCMAKE_CUDA_ARCHITECTURES=...
    endif()
    enable_language(CUDA)
    set(CMAKE_CUDA_STANDARD 17)
    set(CMAKE_CUDA_STANDARD_REQUIRED ON)
    find_package(CUDAToolkit REQUIRED)
    set(EGLIDER_WITH_CUDA ON)
  elseif(EGLIDER_CUDA STREQUAL "ON")
    message(FATAL_ERROR "EGLIDER_CUDA=ON but no CUDA compiler was found (set CMAKE_CUDA_COMPILER)")
  endif()
endif()
message(STATUS "eglider: CUDA backend ${EGLIDER_WITH_CUDA}")
# MPI (Open MPI from Debian: openmpi-bin, libopenmpi-dev) spreads one campaign over ranks and
# nodes (docs/scaling.md); without it eglider runs as one process.
set(EGLIDER_MPI AUTO CACHE STRING "Build MPI campaigns: AUTO (when MPI is found), ON or OFF")
set_property(CACHE EGLIDER_MPI PROPERTY STRINGS AUTO ON OFF)
if(NOT EGLIDER_MPI MATCHES "^(AUTO|ON|OFF)$")
  message(FATAL_ERROR "EGLIDER_MPI must be AUTO, ON or OFF (got '${EGLIDER_MPI}')")
endif()
set(EGLIDER_WITH_MPI OFF)
if(NOT EGLIDER_MPI STREQUAL "OFF")
  if(EGLIDER_MPI STREQUAL "ON")
    find_package(MPI REQUIRED COMPONENTS CXX)
  else()
    find_package(MPI QUIET COMPONENTS CXX)
  endif()
  if(MPI_CXX_FOUND)
    set(EGLIDER_WITH_MPI ON)
  endif()
endif()
message(STATUS "eglider: MPI ${EGLIDER_WITH_MPI}")
include(tests/fuzz/fuzz_flags.cmake)  # EGLIDER_FUZZ: sanitizer flags for every target

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C HL)
# zlib: the per-sample datasets' deflate, run on all host threads (host/base/chunk_compression).
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt REQUIRED)
find_package(Catch2 2.13 REQUIRED)
# Header-only Boost.Math (libboost-dev): the report's chi-square p-values.
find_package(Boost 1.74 REQUIRED)
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)

# One library per layer, each linked only to the layers below it (docs/architecture.md);
# scripts/check-layers.cmake fails the build on an #include that points upward.
function(eglider_add_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  target_compile_options(${name} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic>)
  add_dependencies(${name} eglider_layer_check)
endfunction()

add_custom_target(eglider_layer_check ALL
                  COMMAND ${CMAKE_COMMAND} -DEGLIDER_SOURCE_DIR=${CMAKE_SOURCE_DIR}
                          -P ${CMAKE_SOURCE_DIR}/scripts/check-layers.cmake
                  COMMENT "Checking that every #include points down the layers"
                  VERBATIM)

add_subdirectory(kernels)
add_subdirectory(host/base)
add_subdirectory(fields)
add_subdirectory(host/model)
add_subdirectory(host/engine)
add_subdirectory(analysis)
add_subdirectory(host/outputs)
add_subdirectory(host/campaign)
add_subdirectory(analysis/report/plot)
add_subdirectory(analysis/report)
add_subdirectory(host/cli)
option(EGLIDER_BENCH "Build bench/, the benchmark suite (CUDA builds only; bench/run-all.sh)" OFF)
if(EGLIDER_BENCH AND EGLIDER_WITH_CUDA)
  add_subdirectory(bench)
endif()

enable_testing()
add_subdirectory(tests)
