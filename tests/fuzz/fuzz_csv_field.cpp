// Fuzz target: the CSV field importer (x, y, z, Ex, Ey, Ez, phi on a regular grid,
// docs/field-import.md) on arbitrary bytes. InputError naming the file and line is the expected
// refusal; anything else escaping, a crash or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>

#include "fields/formats/csv_import.h"
#include "host/base/errors.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static eglider::fuzz::InputFile input("field.csv");
  const std::string& path = input.write(data, size);
  try {
    (void)eglider::import_csv_field(path);
  } catch (const eglider::InputError&) {
    // expected rejection
  }
  return 0;
}
