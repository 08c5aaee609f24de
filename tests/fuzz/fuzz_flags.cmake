# EGLIDER_FUZZ: a build of the fuzz targets in tests/fuzz/ (docs/fuzzing.md) with clang's
# libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer. Off by default; it needs its own
# build directory, since every library is compiled with the sanitizers and coverage
# instrumentation (fuzzer-no-link) so that the fuzzer sees the loaders' branches.
option(EGLIDER_FUZZ "Build the libFuzzer targets of tests/fuzz/ (clang only; own build dir)" OFF)
if(NOT EGLIDER_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "EGLIDER_FUZZ=ON needs clang (libFuzzer): configure a separate build "
                      "directory with -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14")
endif()
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=fuzzer)
check_cxx_source_compiles(
  "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }"
  EGLIDER_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(NOT EGLIDER_HAVE_LIBFUZZER)
  message(FATAL_ERROR "EGLIDER_FUZZ=ON: clang cannot link -fsanitize=fuzzer "
                      "(Debian: apt-get install libfuzzer-14-dev)")
endif()
# -O1 and frame pointers: the usual libFuzzer trade between speed and readable stack traces.
# UBSan findings abort (no recovery) so that libFuzzer records them as crashes.
add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer -g -O1)
add_link_options(-fsanitize=address,undefined)
message(STATUS "eglider: fuzz build (libFuzzer, ASan, UBSan)")
