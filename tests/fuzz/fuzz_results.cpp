// Fuzz target: the results file reader the report is drawn from (HDF5, docs/results-format.md)
// on arbitrary bytes. InputError is the expected refusal; anything else escaping, a crash or a
// sanitizer report is a bug.
#include <cstddef>
#include <cstdint>

#include "host/base/errors.h"
#include "host/outputs/results_file_reader.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static eglider::fuzz::InputFile input("results.h5");
  const std::string& path = input.write(data, size);
  try {
    (void)eglider::read_campaign_results(path);
  } catch (const eglider::InputError&) {
    // expected rejection
  }
  return 0;
}
