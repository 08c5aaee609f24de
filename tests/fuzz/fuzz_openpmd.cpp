// Fuzz target: the openPMD importer (HDF5 meshes, docs/field-import.md) on arbitrary bytes, with
// the default selection (the only or last iteration, meshes E and phi), as a user's command reads
// them: first in a child process (host/base/hdf5_probe.h), so a fault of the HDF5 library is an
// InputError here. InputError is the expected refusal; anything else escaping, a crash or a
// sanitizer report in this process is a bug.
#include <cstddef>
#include <cstdint>

#include "fields/formats/openpmd_import.h"
#include "host/base/errors.h"
#include "tests/fuzz/raw_hdf5_fuzz_setup.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static eglider::fuzz::InputFile& input = eglider::fuzz::raw_hdf5_input("openpmd.h5");
  const std::string& path = input.write(data, size);
  try {
    (void)eglider::import_openpmd_field(path);
  } catch (const eglider::InputError&) {
    // expected rejection
  }
  return 0;
}
