// Fuzz target: eglider's own field file reader (HDF5, docs/field-format.md) on arbitrary bytes,
// as a user's command reads them: first in a child process (host/base/hdf5_probe.h), so a fault
// of the HDF5 library is an InputError here. InputError is the expected refusal; anything else
// escaping, a crash or a sanitizer report in this process is a bug.
#include <cstddef>
#include <cstdint>

#include "fields/formats/native_field_file.h"
#include "host/base/errors.h"
#include "tests/fuzz/raw_hdf5_fuzz_setup.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static eglider::fuzz::InputFile& input = eglider::fuzz::raw_hdf5_input("field.h5");
  const std::string& path = input.write(data, size);
  try {
    (void)eglider::read_native_field(path);
  } catch (const eglider::InputError&) {
    // expected rejection
  }
  return 0;
}
