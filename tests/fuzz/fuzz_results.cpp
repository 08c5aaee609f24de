// Fuzz target: the results file reader the report is drawn from (HDF5, docs/results-format.md)
// on arbitrary bytes, as eglider report reads them: first in a child process
// (host/base/hdf5_probe.h), so a fault of the HDF5 library is an InputError here. InputError is
// the expected refusal; anything else escaping, a crash or a sanitizer report in this process is
// a bug.
#include <cstddef>
#include <cstdint>

#include "host/base/errors.h"
#include "host/outputs/results_file_reader.h"
#include "tests/fuzz/raw_hdf5_fuzz_setup.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static eglider::fuzz::InputFile& input = eglider::fuzz::raw_hdf5_input("results.h5");
  const std::string& path = input.write(data, size);
  try {
    (void)eglider::read_campaign_results(path);
  } catch (const eglider::InputError&) {
    // expected rejection
  }
  return 0;
}
