// Structure-aware fuzz target of the openPMD importer: the bytes choose how a valid WarpX-like
// file (a 2 x 3 x 4 mesh, C or F order, components as datasets or constant records, staggered or
// not) departs from what the importer expects (structured_hdf5.h). InputError is the expected
// refusal; anything else escaping, a crash or a sanitizer report is a bug.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fields/formats/openpmd_import.h"
#include "host/base/errors.h"
#include "tests/fuzz/structured_fuzz_setup.h"
#include "tests/fuzz/structured_hdf5.h"

namespace {

const std::vector<std::string> kNames = {"junk",
                                         "openPMD",
                                         "openPMDextension",
                                         "basePath",
                                         "meshesPath",
                                         "particlesPath",
                                         "iterationEncoding",
                                         "iterationFormat",
                                         "software",
                                         "softwareVersion",
                                         "data",
                                         "100",
                                         "0",
                                         "-1",
                                         "007",
                                         "18446744073709551616",
                                         "time",
                                         "dt",
                                         "timeUnitSI",
                                         "meshes",
                                         "E",
                                         "B",
                                         "phi",
                                         "rho",
                                         "x",
                                         "y",
                                         "z",
                                         "r",
                                         "t",
                                         "geometry",
                                         "dataOrder",
                                         "axisLabels",
                                         "gridSpacing",
                                         "gridGlobalOffset",
                                         "gridUnitSI",
                                         "unitDimension",
                                         "timeOffset",
                                         "unitSI",
                                         "position",
                                         "value",
                                         "shape",
                                         "cartesian",
                                         "thetaMode",
                                         "C",
                                         "F",
                                         "groupBased",
                                         "fileBased",
                                         "/data/%T/",
                                         "/data/%T/%T",
                                         "meshes/",
                                         "1.1.0",
                                         "2.0.0",
                                         "%T"};

struct Layout {
  bool fortran;
  std::vector<hsize_t> dims;  // as stored: slowest first
};

void mesh_attributes(eglider::fuzz::StructuredFile& f, hid_t record, const Layout& layout,
                     const std::vector<double>& dimension) {
  const std::vector<std::string> c_labels = {"z", "y", "x"}, f_labels = {"x", "y", "z"};
  f.string_attribute(record, "geometry", "cartesian");
  f.string_attribute(record, "dataOrder", layout.fortran ? "F" : "C");
  f.strings_attribute(record, "axisLabels", layout.fortran ? f_labels : c_labels);
  f.numbers_attribute(record, "gridSpacing", {0.5, 0.4, 0.3});
  f.numbers_attribute(record, "gridGlobalOffset", {-1.0, -0.5, 0.0});
  f.number_attribute(record, "gridUnitSI", 1.0);
  f.numbers_attribute(record, "unitDimension", dimension);
  f.number_attribute(record, "timeOffset", 0.0);
}

hid_t component(eglider::fuzz::StructuredFile& f, hid_t location, const std::string& name,
                const Layout& layout, double scale) {
  hid_t object;
  if (f.pick(4) == 1) {  // a constant record component
    object = f.group(location, name);
    f.number_attribute(object, "value", scale);
    std::vector<double> shape(layout.dims.begin(), layout.dims.end());
    if (layout.fortran)
      std::reverse(shape.begin(), shape.end());
    f.numbers_attribute(object, "shape", shape);
  } else {
    std::vector<double> values(layout.dims[0] * layout.dims[1] * layout.dims[2]);
    for (std::size_t i = 0; i < values.size(); ++i)
      values[i] = scale * (1.0 + 0.1 * static_cast<double>(i));
    object = f.dataset(location, name, layout.dims, values);
  }
  f.number_attribute(object, "unitSI", 1.0);
  // Staggered by half a cell along one axis, sometimes (Yee-grid E components).
  std::vector<double> position = {0.0, 0.0, 0.0};
  if (f.pick(4) == 1)
    position[f.pick(3)] = 0.5;
  f.numbers_attribute(object, "position", position);
  return object;
}

void build(eglider::fuzz::StructuredFile& f) {
  const hid_t root = f.root();
  f.string_attribute(root, "openPMD", "1.1.0");
  f.string_attribute(root, "basePath", "/data/%T/");
  f.string_attribute(root, "meshesPath", "meshes/");
  f.string_attribute(root, "iterationEncoding", "groupBased");
  f.string_attribute(root, "iterationFormat", "/data/%T/");
  f.string_attribute(root, "software", "WarpX");
  f.string_attribute(root, "softwareVersion", "23.01");
  const hid_t data = f.group(root, "data");
  for (unsigned extra = f.pick(3); extra > 0; --extra)
    f.group(data, f.name("200"));
  const hid_t iteration = f.group(data, "100");
  f.number_attribute(iteration, "time", 50.0);
  f.number_attribute(iteration, "dt", 0.5);
  f.number_attribute(iteration, "timeUnitSI", 1e-9);
  const hid_t meshes = f.group(iteration, "meshes");
  Layout layout;
  layout.fortran = f.pick(4) == 1;
  layout.dims = {2, 3, 4};
  const hid_t e = f.group(meshes, "E");
  mesh_attributes(f, e, layout, {1, 1, -3, -1, 0, 0, 0});
  component(f, e, "x", layout, 1.0);
  component(f, e, "y", layout, -2.0);
  component(f, e, "z", layout, 0.5);
  f.junk(e);
  const hid_t phi = component(f, meshes, "phi", layout, 3.0);
  mesh_attributes(f, phi, layout, {2, 1, -3, -1, 0, 0, 0});
  f.junk(meshes);
  f.junk(root);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static eglider::fuzz::InputFile& input = eglider::fuzz::structured_input("openpmd.h5");
  eglider::fuzz::StructuredFile file(data, size, kNames);
  build(file);
  const std::string path = file.write(input);
  if (path.empty())
    return 0;
  try {
    (void)eglider::import_openpmd_field(path, eglider::OpenPmdSelection{});
  } catch (const eglider::InputError&) {
    // expected rejection
  }
  return 0;
}
