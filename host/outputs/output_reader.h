#pragma once
// Reading the analysis outputs for the report: which eglider file a path is (its root `format`
// attribute, output_header.h), what wrote it, and its datasets with the shapes the report
// expects. Every error is an InputError that names the file.
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/base/hdf5.h"

namespace eglider {

// Root attributes every eglider output carries, plus the field's description where written.
struct AnalysisFileInfo {
  std::string path;
  std::string format;  // "eglider-zvc", "eglider-hover", "eglider-equilibria", "eglider-results"
  std::string eglider_version;
  std::string git_sha;
  std::string created_utc;
  nlohmann::json field;  // null when the file has no field attribute
  bool field_synthetic = false;
};

struct OpenAnalysisFile {
  h5::Handle file;
  AnalysisFileInfo info;
};

// InputError naming the path when it is not an HDF5 file, has no format attribute or a
// format_version other than 1. Only these root attributes are probed (host/base/hdf5_probe.h):
// a caller that reads on from the file does it all inside read_hdf5_input.
OpenAnalysisFile open_analysis_file(const std::string& path);

// A map as the report shows it, read at every stride-th node: the first column at x_first, the
// last at x_last (likewise rows in y). The same layout as the plotting grid (plot/grid_samples.h),
// which the report converts it to; plotting sits above this layer, so the readers cannot fill it.
struct SampledImage {
  double x_first = 0.0;
  double x_last = 1.0;
  double y_first = 0.0;
  double y_last = 1.0;
  int columns = 0;
  int rows = 0;
  std::vector<double> values;  // values[row * columns + column]; NaN where there is no value
};

// The RIC axis of a `ric_axis` attribute: 0 for "x", 1 for "y", 2 for "z", -1 otherwise.
int ric_axis_index(const std::string& axis);

constexpr int kEquilibriumClassCount = 3;  // 0 stable, 1 gyroscopically_stable, 2 unstable

// A class code read from a file as a number: 0..2, or -1 for anything else (NaN included).
int class_code(double value);

// A numeric dataset read as doubles; InputError unless its shape is `dims` (0 in dims: any
// length along that axis). The caller bounds the size through the shape it accepts.
std::vector<double> read_doubles(hid_t location, const std::string& path,
                                 const std::vector<hsize_t>& dims);
std::vector<hsize_t> shape_of(hid_t location, const std::string& path);

// A 2-D image [rows][columns] read at every `stride`-th node along both axes (hyperslab), so a
// 16384 x 16384 map costs only what the report shows.
std::vector<double> read_image_strided(hid_t location, const std::string& path, hsize_t rows,
                                       hsize_t columns, hsize_t stride);
// The stride that keeps an image at most `most` nodes along each axis.
hsize_t image_stride(hsize_t rows, hsize_t columns, hsize_t most);

// A 1-D dataset of strings (variable- or fixed-length).
std::vector<std::string> read_strings(hid_t location, const std::string& path);

// An attribute holding JSON text; InputError naming it when it does not parse.
nlohmann::json read_json_attribute(hid_t object, const std::string& name);

// The class names of a `names` attribute, "a,b,c" or a list.
std::vector<std::string> class_names(hid_t dataset);

// Values at [section][key] of a campaign's resolved settings (`resolved_json`): a number (NaN
// when absent or not a number), a list of numbers (empty likewise) or text (`fallback`).
double resolved_number(const nlohmann::json& resolved, const char* section, const char* key);
std::vector<double> resolved_numbers(const nlohmann::json& resolved, const char* section,
                                     const char* key);
std::string resolved_text(const nlohmann::json& resolved, const char* section, const char* key,
                          const std::string& fallback);

}  // namespace eglider
