#pragma once
// What every raw-byte HDF5 target sets up once: its input file, and the bounds of the child
// process that reads each input first (host/base/hdf5_probe.h), so that a fault of the HDF5
// library in the child is what a user gets, an InputError, and never a finding of libFuzzer's:
// the memory limit of `--max-memory 256M` bounds the child to 768 MiB more than this process has
// mapped, below libFuzzer's -malloc_limit_mb of 1 GiB for one allocation; a probe time of 1 s
// kills a child HDF5 loops in well inside libFuzzer's -timeout of 10 s, which also covers this
// process's own read of an input the child finished. A seed takes about 15 ms there; mutants of
// an input HDF5 loops on mostly loop too, so each such input costs the whole probe time (at 3 s,
// native_field ran 4 inputs a second).
#include <chrono>
#include <cstdint>
#include <string>

#include "host/base/hdf5_probe.h"
#include "host/base/memory_limit.h"
#include "tests/fuzz/fuzz_input_file.h"

namespace eglider::fuzz {

inline InputFile& raw_hdf5_input(const std::string& name) {
  set_memory_limit_bytes(std::uint64_t{256} << 20);
  set_hdf5_probe_base_time(std::chrono::seconds(1));
  static InputFile input(name);
  return input;
}

}  // namespace eglider::fuzz
