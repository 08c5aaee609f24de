// results_equal A.h5 B.h5: exit 0 when every dataset under /samples (values, shape, type) and
// the sample count and outcome counts of /summary are identical in the two results files, else
// 1 with the first difference. Read with the HDF5 C library alone, independently of eglider's
// reader, for the tests that compare a resumed, MPI, or merged run with an uninterrupted one.
#include <hdf5.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

struct Visit {
  hid_t other;
  std::string difference;
  int datasets = 0;
};

std::vector<unsigned char> dataset_bytes(hid_t dataset, std::vector<hsize_t>* dims,
                                         hid_t* class_out) {
  const hid_t space = H5Dget_space(dataset);
  dims->assign(static_cast<size_t>(H5Sget_simple_extent_ndims(space)), 0);
  H5Sget_simple_extent_dims(space, dims->data(), nullptr);
  const hid_t type = H5Dget_type(dataset);
  const hid_t native = H5Tget_native_type(type, H5T_DIR_ASCEND);
  *class_out = H5Tget_class(type);
  std::vector<unsigned char> bytes(H5Tget_size(native) *
                                   static_cast<size_t>(H5Sget_simple_extent_npoints(space)));
  if (H5Dread(dataset, native, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()) < 0)
    bytes.clear();
  H5Tclose(native);
  H5Tclose(type);
  H5Sclose(space);
  return bytes;
}

herr_t compare_object(hid_t root, const char* name, const H5O_info_t* info, void* data) {
  Visit* visit = static_cast<Visit*>(data);
  if (info->type != H5O_TYPE_DATASET || !visit->difference.empty())
    return 0;
  ++visit->datasets;
  if (H5Lexists(visit->other, name, H5P_DEFAULT) <= 0) {
    visit->difference = std::string("/samples/") + name + " missing in the other file";
    return 1;
  }
  const hid_t a = H5Dopen2(root, name, H5P_DEFAULT);
  const hid_t b = H5Dopen2(visit->other, name, H5P_DEFAULT);
  std::vector<hsize_t> dims_a, dims_b;
  hid_t class_a = 0, class_b = 0;
  const auto bytes_a = dataset_bytes(a, &dims_a, &class_a);
  const auto bytes_b = dataset_bytes(b, &dims_b, &class_b);
  if (dims_a != dims_b || class_a != class_b || bytes_a.empty() || bytes_a != bytes_b)
    visit->difference = std::string("/samples/") + name + " differs";
  H5Dclose(a);
  H5Dclose(b);
  return visit->difference.empty() ? 0 : 1;
}

bool read_attribute(hid_t object, const char* name, double* value) {
  if (H5Aexists(object, name) <= 0)
    return false;
  const hid_t attribute = H5Aopen(object, name, H5P_DEFAULT);
  const bool ok = H5Aread(attribute, H5T_NATIVE_DOUBLE, value) >= 0;
  H5Aclose(attribute);
  return ok;
}

std::string compare_summary(hid_t file_a, hid_t file_b) {
  const char* names[] = {
      "samples",      "count_held",       "count_lost_hold", "count_impact",
      "count_escape", "count_left_field", "count_nonfinite", "count_integrator_failure"};
  const hid_t a = H5Gopen2(file_a, "summary", H5P_DEFAULT);
  const hid_t b = H5Gopen2(file_b, "summary", H5P_DEFAULT);
  std::string difference;
  for (const char* name : names) {
    double value_a = -1, value_b = -2;
    if (!read_attribute(a, name, &value_a) || !read_attribute(b, name, &value_b) ||
        value_a != value_b) {
      difference = std::string("/summary ") + name + " differs";
      break;
    }
  }
  H5Gclose(a);
  H5Gclose(b);
  return difference;
}

hid_t open_file(const char* path) {
  return H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: results_equal A.h5 B.h5\n");
    return 2;
  }
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t a = open_file(argv[1]);
  const hid_t b = open_file(argv[2]);
  if (a < 0 || b < 0) {
    std::fprintf(stderr, "results_equal: cannot open %s\n", a < 0 ? argv[1] : argv[2]);
    return 1;
  }
  const hid_t samples_a = H5Gopen2(a, "samples", H5P_DEFAULT);
  const hid_t samples_b = H5Gopen2(b, "samples", H5P_DEFAULT);
  Visit visit{samples_b, "", 0};
  H5Ovisit(samples_a, H5_INDEX_NAME, H5_ITER_INC, compare_object, &visit);
  Visit reverse{samples_a, "", 0};  // nothing extra in the second file
  H5Ovisit(samples_b, H5_INDEX_NAME, H5_ITER_INC, compare_object, &reverse);
  std::string difference = !visit.difference.empty() ? visit.difference : reverse.difference;
  if (difference.empty() && visit.datasets == 0)
    difference = "no dataset under /samples";
  if (difference.empty())
    difference = compare_summary(a, b);
  if (!difference.empty()) {
    std::fprintf(stderr, "results_equal: %s and %s: %s\n", argv[1], argv[2], difference.c_str());
    return 1;
  }
  std::printf("results_equal: %d datasets and the summary counts identical\n", visit.datasets);
  return 0;
}
