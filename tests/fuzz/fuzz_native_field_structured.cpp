// Structure-aware fuzz target of eglider's field file reader (docs/field-format.md): the bytes
// choose how a valid 4 x 3 x 3 field file departs from the format (structured_hdf5.h), so every
// key, shape, type and value check of read_native_field is reached. InputError is the expected
// refusal; anything else escaping, a crash or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fields/formats/native_field_file.h"
#include "host/base/errors.h"
#include "tests/fuzz/structured_fuzz_setup.h"
#include "tests/fuzz/structured_hdf5.h"

namespace {

const std::vector<std::string> kNames = {"junk",
                                         "format",
                                         "format_version",
                                         "eglider_version",
                                         "git_sha",
                                         "created_utc",
                                         "synthetic",
                                         "source",
                                         "provenance",
                                         "model_parameters",
                                         "plasma_parameters",
                                         "symmetry",
                                         "body_center_grid_m",
                                         "frame",
                                         "x_m",
                                         "y_m",
                                         "z_m",
                                         "E_x",
                                         "E_y",
                                         "E_z",
                                         "phi",
                                         "units",
                                         "long_name",
                                         "eglider-field",
                                         "eglider-results",
                                         "none",
                                         "mirror-y",
                                         "mirror-z",
                                         "quarter-yz",
                                         "V m-1",
                                         "V",
                                         "m",
                                         "{}",
                                         "{\"a\": 1}",
                                         "[",
                                         "null"};

void build(eglider::fuzz::StructuredFile& f) {
  const hid_t root = f.root();
  f.string_attribute(root, "format", "eglider-field");
  f.number_attribute(root, "format_version", 1.0);
  f.string_attribute(root, "eglider_version", "0.1.0");
  f.number_attribute(root, "synthetic", 1.0);
  f.string_attribute(root, "source", "synthetic:linear");
  f.string_attribute(root, "provenance", "fuzz");
  f.string_attribute(root, "model_parameters", "{\"model\": \"linear\"}");
  f.string_attribute(root, "plasma_parameters", "{}");
  f.string_attribute(root, "symmetry", f.pick(4) == 1 ? "mirror-y" : "none");
  f.numbers_attribute(root, "body_center_grid_m", {20.0, 0.0, 0.0});
  const std::vector<hsize_t> counts = {4, 3, 3};  // x, y, z
  const double origin[3] = {20.0, -2.0, -2.0};
  const char* axes[3] = {"x_m", "y_m", "z_m"};
  for (int a = 0; a < 3; ++a) {
    std::vector<double> values(counts[a]);
    for (std::size_t i = 0; i < values.size(); ++i)
      values[i] = origin[a] + 2.0 * static_cast<double>(i);
    const hid_t scale = f.dataset(root, axes[a], {counts[a]}, values);
    f.string_attribute(scale, "units", "m");
  }
  const char* components[4] = {"E_x", "E_y", "E_z", "phi"};
  for (int c = 0; c < 4; ++c) {
    std::vector<double> values(counts[0] * counts[1] * counts[2]);
    for (std::size_t n = 0; n < values.size(); ++n)
      values[n] = 0.25 * static_cast<double>(n) - c;
    const hid_t dataset = f.dataset(root, components[c], {counts[2], counts[1], counts[0]}, values);
    f.string_attribute(dataset, "units", c < 3 ? "V m-1" : "V");
    f.junk(dataset);
  }
  f.junk(root);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static eglider::fuzz::InputFile& input = eglider::fuzz::structured_input("field.h5");
  eglider::fuzz::StructuredFile file(data, size, kNames);
  build(file);
  const std::string path = file.write(input);
  if (path.empty())
    return 0;
  try {
    (void)eglider::read_native_field(path);
  } catch (const eglider::InputError&) {
    // expected rejection
  }
  return 0;
}
