// Fuzz target: eglider's own field file reader (HDF5, docs/field-format.md) on arbitrary bytes.
// InputError is the expected refusal; anything else escaping, a crash or a sanitizer report is a
// bug (in eglider's reader, or in the uninstrumented HDF5 library underneath it).
#include <cstddef>
#include <cstdint>

#include "fields/formats/native_field_file.h"
#include "host/base/errors.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static eglider::fuzz::InputFile input("field.h5");
  const std::string& path = input.write(data, size);
  try {
    (void)eglider::read_native_field(path);
  } catch (const eglider::InputError&) {
    // expected rejection
  }
  return 0;
}
