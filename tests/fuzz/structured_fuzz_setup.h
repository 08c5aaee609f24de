#pragma once
// What every structure-aware HDF5 target sets up once: its input file; a memory limit as
// `--max-memory 256M` would set, so that a file claiming a large grid is refused by eglider's
// estimate (an InputError) well below libFuzzer's -malloc_limit_mb, as on a user's machine it is
// refused below half the physical memory; and the loaders' reads in this process alone, without
// the child process that reads a user's file first (host/base/hdf5_probe.h): these files are well
// formed, so a fault is eglider's own, and in a child it would come back as an InputError that
// the sanitizers never see. HDF5's free lists keep the blocks of every file it opens (the
// metadata cache alone is several hundred KB) instead of returning them to the allocator: with
// two files per input (built, then loaded), returning them made every input map and fault in
// fresh pages under ASan, most of the run time.
#include <hdf5.h>

#include <cstdint>
#include <string>

#include "host/base/hdf5_probe.h"
#include "host/base/memory_limit.h"
#include "tests/fuzz/fuzz_input_file.h"

namespace eglider::fuzz {

inline InputFile& structured_input(const std::string& name) {
  set_memory_limit_bytes(std::uint64_t{256} << 20);
  disable_hdf5_probe();
  constexpr int kListBytes = 16 << 20, kGlobalBytes = 64 << 20;
  H5set_free_list_limits(kGlobalBytes, kListBytes, kGlobalBytes, kListBytes, kGlobalBytes,
                         kListBytes);
  static InputFile input(name);
  return input;
}

}  // namespace eglider::fuzz
