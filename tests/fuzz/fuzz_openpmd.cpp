// Fuzz target: the openPMD importer (HDF5 meshes, docs/field-import.md) on arbitrary bytes, with
// the default selection (the only or last iteration, meshes E and phi). InputError is the
// expected refusal; anything else escaping, a crash or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>

#include "fields/formats/openpmd_import.h"
#include "host/base/errors.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static eglider::fuzz::InputFile input("openpmd.h5");
  const std::string& path = input.write(data, size);
  try {
    (void)eglider::import_openpmd_field(path);
  } catch (const eglider::InputError&) {
    // expected rejection
  }
  return 0;
}
