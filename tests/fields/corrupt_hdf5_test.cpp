// A field file that crashes the HDF5 library (1.10.8, Debian 12) inside its parser: every field
// reader refuses it with one InputError naming the file, and this process goes on. The file is
// written and damaged at test time (tests/support/corrupt_hdf5.h); that it really kills a bare
// HDF5 reader is checked first, without eglider.
#include <catch2/catch.hpp>

#include <csignal>
#include <string>

#include "fields/field_loader.h"
#include "fields/formats/native_field_file.h"
#include "fields/formats/openpmd_import.h"
#include "host/base/errors.h"
#include "tests/support/corrupt_hdf5.h"
#include "tests/support/temp_dir.h"

namespace eglider {
namespace {

using Catch::Matchers::Message;

TEST_CASE("A native field file that crashes HDF5 is an InputError naming the file",
          "[fields][hdf5][corrupt]") {
  testing::TempDir dir("eglider-corrupt-field");
  const std::string path = dir.file("field.h5");
  testing::write_hdf5_with_corrupt_heap_index(path, "format", kNativeFieldFormat);
  REQUIRE(testing::signal_reading_string_attribute(path, "format") == SIGSEGV);

  CHECK_THROWS_MATCHES(load_field_file(path), InputError, Message(testing::segfault_refusal(path)));
  CHECK_THROWS_MATCHES(read_native_field(path), InputError,
                       Message(testing::segfault_refusal(path)));
  CHECK_THROWS_MATCHES(is_native_field_file(path), InputError,
                       Message(testing::segfault_refusal(path)));
  // The same file, asked again: this process survived every fault and still reads HDF5.
  CHECK_THROWS_MATCHES(load_field_file(path), InputError, Message(testing::segfault_refusal(path)));
}

TEST_CASE("An openPMD file that crashes HDF5 is an InputError naming the file",
          "[fields][hdf5][corrupt]") {
  testing::TempDir dir("eglider-corrupt-field");
  const std::string path = dir.file("openpmd.h5");
  testing::write_hdf5_with_corrupt_heap_index(path, "openPMD", "1.1.0");
  REQUIRE(testing::signal_reading_string_attribute(path, "openPMD") == SIGSEGV);

  CHECK_THROWS_MATCHES(import_openpmd_field(path), InputError,
                       Message(testing::segfault_refusal(path)));
  // Telling the format needs only the attribute's existence, which the damage leaves readable;
  // the loader then reads the file as openPMD and meets the crash.
  CHECK(is_openpmd_file(path));
  CHECK_THROWS_MATCHES(load_field_file(path), InputError, Message(testing::segfault_refusal(path)));
}

}  // namespace
}  // namespace eglider
