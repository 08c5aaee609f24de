#pragma once
// What every structure-aware HDF5 target sets up once: its input file, and a memory limit as
// `--max-memory 256M` would set, so that a file claiming a large grid is refused by eglider's
// estimate (an InputError) well below libFuzzer's -malloc_limit_mb, as on a user's machine it is
// refused below half the physical memory. HDF5's free lists keep the blocks of every file it
// opens (the metadata cache alone is several hundred KB) instead of returning them to the
// allocator: with two files per input (built, then loaded), returning them made every input
// map and fault in fresh pages under ASan, most of the run time.
#include <hdf5.h>

#include <cstdint>
#include <string>

#include "host/base/memory_limit.h"
#include "tests/fuzz/fuzz_input_file.h"

namespace eglider::fuzz {

inline InputFile& structured_input(const std::string& name) {
  set_memory_limit_bytes(std::uint64_t{256} << 20);
  constexpr int kListBytes = 16 << 20, kGlobalBytes = 64 << 20;
  H5set_free_list_limits(kGlobalBytes, kListBytes, kGlobalBytes, kListBytes, kGlobalBytes,
                         kListBytes);
  static InputFile input(name);
  return input;
}

}  // namespace eglider::fuzz
