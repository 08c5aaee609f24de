// Writes small openPMD files for the openPMD fuzz target's seed corpus, with the raw HDF5 C API
// the way openPMD-api and h5py write them (as tests/fields/openpmd_import_test.cpp does): a
// WarpX-like C-order file and a legacy F-order file with variable-length strings and a constant
// component, so the fuzzer starts from inputs the importer accepts and both string kinds.
// Usage: eglider_fuzz_openpmd_seed OUT_DIR
#include <hdf5.h>

#include <cstdio>
#include <string>
#include <vector>

namespace {

bool variable_strings = false;

void put_string(hid_t object, const char* name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  const hid_t space = H5Screate(H5S_SCALAR);
  hid_t attribute;
  if (variable_strings) {
    H5Tset_size(type, H5T_VARIABLE);
    const char* pointer = value.c_str();
    attribute = H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(attribute, type, &pointer);
  } else {
    H5Tset_size(type, value.size() + 1);
    attribute = H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(attribute, type, value.c_str());
  }
  H5Aclose(attribute);
  H5Sclose(space);
  H5Tclose(type);
}

void put_labels(hid_t object, const char* name, const char* const labels[3]) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  const hsize_t count = 3;
  const hid_t space = H5Screate_simple(1, &count, nullptr);
  hid_t attribute;
  if (variable_strings) {
    H5Tset_size(type, H5T_VARIABLE);
    attribute = H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(attribute, type, labels);
  } else {
    H5Tset_size(type, 2);
    const char packed[6] = {labels[0][0], 0, labels[1][0], 0, labels[2][0], 0};
    attribute = H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(attribute, type, packed);
  }
  H5Aclose(attribute);
  H5Sclose(space);
  H5Tclose(type);
}

void put_doubles(hid_t object, const char* name, const std::vector<double>& values) {
  const hsize_t count = values.size();
  const hid_t space = count == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &count, nullptr);
  const hid_t attribute = H5Acreate2(object, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attribute, H5T_NATIVE_DOUBLE, values.data());
  H5Aclose(attribute);
  H5Sclose(space);
}

void put_mesh_attributes(hid_t record, bool fortran, const std::vector<double>& dimension) {
  static const char* const kC[3] = {"z", "y", "x"};
  static const char* const kF[3] = {"x", "y", "z"};
  put_string(record, "geometry", "cartesian");
  put_string(record, "dataOrder", fortran ? "F" : "C");
  put_labels(record, "axisLabels", fortran ? kF : kC);
  put_doubles(record, "gridSpacing", {0.5, 0.4, 0.3});
  put_doubles(record, "gridGlobalOffset", {-1.0, -0.5, 0.0});
  put_doubles(record, "gridUnitSI", {1.0});
  put_doubles(record, "unitDimension", dimension);
  put_doubles(record, "timeOffset", {0.0});
}

// A 2 x 3 x 4 component: a dataset, or a constant group with `value` and `shape` (stored, like
// every per-axis attribute, fastest axis first in F order).
hid_t put_component(hid_t location, const char* name, double scale, bool constant, bool fortran) {
  const hsize_t dims[3] = {2, 3, 4};
  hid_t object;
  if (constant) {
    object = H5Gcreate2(location, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    put_doubles(object, "value", {scale});
    const hsize_t three = 3;
    const unsigned long long shape[3] = {fortran ? 4ULL : 2ULL, 3, fortran ? 2ULL : 4ULL};
    const hid_t space = H5Screate_simple(1, &three, nullptr);
    const hid_t attribute =
        H5Acreate2(object, "shape", H5T_STD_U64LE, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(attribute, H5T_NATIVE_ULLONG, shape);
    H5Aclose(attribute);
    H5Sclose(space);
  } else {
    std::vector<double> values(24);
    for (std::size_t i = 0; i < values.size(); ++i)
      values[i] = scale * (1.0 + 0.1 * static_cast<double>(i));
    const hid_t space = H5Screate_simple(3, dims, nullptr);
    object =
        H5Dcreate2(location, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(object, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    H5Sclose(space);
  }
  put_doubles(object, "unitSI", {1.0});
  put_doubles(object, "position", {0.0, 0.0, 0.0});
  return object;
}

int write_file(const std::string& path, bool fortran) {
  variable_strings = fortran;
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) {
    std::fprintf(stderr, "cannot create %s\n", path.c_str());
    return 1;
  }
  put_string(file, "openPMD", "1.1.0");
  put_string(file, "basePath", "/data/%T/");
  put_string(file, "meshesPath", "meshes/");
  put_string(file, "iterationEncoding", "groupBased");
  put_string(file, "iterationFormat", "/data/%T/");
  put_string(file, "software", "WarpX");
  const hid_t data = H5Gcreate2(file, "data", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t iteration = H5Gcreate2(data, "100", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  put_doubles(iteration, "time", {50.0});
  put_doubles(iteration, "dt", {0.5});
  put_doubles(iteration, "timeUnitSI", {1e-9});
  const hid_t meshes = H5Gcreate2(iteration, "meshes", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t e = H5Gcreate2(meshes, "E", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  put_mesh_attributes(e, fortran, {1, 1, -3, -1, 0, 0, 0});
  H5Oclose(put_component(e, "x", 1.0, false, fortran));
  H5Oclose(put_component(e, "y", -2.0, fortran, fortran));
  H5Oclose(put_component(e, "z", 0.5, false, fortran));
  const hid_t phi = put_component(meshes, "phi", 3.0, false, fortran);
  put_mesh_attributes(phi, fortran, {2, 1, -3, -1, 0, 0, 0});
  H5Oclose(phi);
  H5Gclose(e);
  H5Gclose(meshes);
  H5Gclose(iteration);
  H5Gclose(data);
  return H5Fclose(file) < 0 ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  return write_file(dir + "/warpx_c_order.h5", false) |
         write_file(dir + "/legacy_f_order.h5", true);
}
