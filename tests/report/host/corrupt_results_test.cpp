// A results or analysis file that crashes the HDF5 library (1.10.8, Debian 12) inside its parser:
// the readers behind eglider report, merge and --resume refuse it with one InputError naming the
// file, and this process goes on. The file is written and damaged at test time
// (tests/support/corrupt_hdf5.h); that it really kills a bare HDF5 reader is checked first.
#include <catch2/catch.hpp>

#include <csignal>
#include <string>

#include "analysis/report/report_analyses.h"
#include "host/base/errors.h"
#include "host/outputs/output_reader.h"
#include "host/outputs/results_file.h"
#include "host/outputs/results_file_reader.h"
#include "host/outputs/results_merge.h"
#include "host/outputs/zvc_file.h"
#include "tests/support/corrupt_hdf5.h"
#include "tests/support/temp_dir.h"

namespace eglider {
namespace {

using Catch::Matchers::Message;

TEST_CASE("A results file that crashes HDF5 is an InputError naming the file",
          "[report][hdf5][corrupt]") {
  testing::TempDir dir("eglider-corrupt-results");
  const std::string path = dir.file("results.h5");
  testing::write_hdf5_with_corrupt_heap_index(path, "format", kResultsFormat);
  REQUIRE(testing::signal_reading_string_attribute(path, "format") == SIGSEGV);

  CHECK_THROWS_MATCHES(read_campaign_results(path), InputError,
                       Message(testing::segfault_refusal(path)));
  CHECK_THROWS_MATCHES(require_results_file(path, true), InputError,
                       Message(testing::segfault_refusal(path)));
  CHECK_THROWS_MATCHES(open_analysis_file(path), InputError,
                       Message(testing::segfault_refusal(path)));
  CHECK_THROWS_MATCHES(analysis_sections({path}, ""), InputError,
                       Message(testing::segfault_refusal(path)));
  CHECK_THROWS_MATCHES(merge_results_files({path}, dir.file("merged.h5"), "eglider merge"),
                       InputError, Message(testing::segfault_refusal(path)));
}

TEST_CASE("An analysis file that crashes HDF5 is an InputError naming the file",
          "[report][hdf5][corrupt]") {
  testing::TempDir dir("eglider-corrupt-results");
  const std::string path = dir.file("zvc.h5");
  testing::write_hdf5_with_corrupt_heap_index(path, "format", kZvcFormat);
  REQUIRE(testing::signal_reading_string_attribute(path, "format") == SIGSEGV);

  CHECK_THROWS_MATCHES(analysis_sections({path}, ""), InputError,
                       Message(testing::segfault_refusal(path)));
}

}  // namespace
}  // namespace eglider
