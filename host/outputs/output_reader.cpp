#include "host/outputs/output_reader.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "host/base/errors.h"
#include "host/base/hdf5_probe.h"

namespace eglider {
namespace {

std::string shape_text(const std::vector<hsize_t>& dims) {
  std::string text = "[";
  for (std::size_t i = 0; i < dims.size(); ++i) {
    text += (i ? ", " : "") + (dims[i] == 0 ? std::string("n") : std::to_string(dims[i]));
  }
  return text + "]";
}

void require(bool ok, const std::string& what) {
  if (!ok) {
    throw InputError(what);
  }
}

OpenAnalysisFile open_header(const std::string& path) {
  OpenAnalysisFile open;
  open.file = h5::open_file_read(path);
  AnalysisFileInfo& info = open.info;
  info.path = path;
  require(h5::has_attribute(open.file, "format"),
          "'" + path + "' has no root 'format' attribute: not an eglider output");
  info.format = h5::read_string_attribute(open.file, "format");
  require(h5::has_attribute(open.file, "format_version") &&
              h5::read_double_attribute(open.file, "format_version") == 1.0,
          "'" + path + "': " + info.format + " format_version other than 1 is not supported");
  const auto text = [&](const char* name) {
    return h5::has_attribute(open.file, name) ? h5::read_string_attribute(open.file, name)
                                              : std::string("unknown");
  };
  info.eglider_version = text("eglider_version");
  info.git_sha = text("git_sha");
  info.created_utc = text("created_utc");
  if (h5::has_attribute(open.file, "field")) {
    info.field = read_json_attribute(open.file, "field");
  }
  info.field_synthetic = h5::has_attribute(open.file, "field_synthetic") &&
                         h5::read_double_attribute(open.file, "field_synthetic") != 0.0;
  return open;
}

}  // namespace

OpenAnalysisFile open_analysis_file(const std::string& path) {
  OpenAnalysisFile open;
  read_hdf5_input(path, [&] { open = open_header(path); });
  return open;
}

int ric_axis_index(const std::string& axis) {
  return axis == "x" ? 0 : axis == "y" ? 1 : axis == "z" ? 2 : -1;
}

int class_code(double value) {
  const bool known = value >= 0.0 && value < kEquilibriumClassCount && value == std::floor(value);
  return known ? static_cast<int>(value) : -1;
}

std::vector<hsize_t> shape_of(hid_t location, const std::string& path) {
  h5::Handle dataset = h5::open_dataset(location, path);
  return h5::dataset_dims(dataset);
}

std::vector<double> read_doubles(hid_t location, const std::string& path,
                                 const std::vector<hsize_t>& dims) {
  h5::Handle dataset = h5::open_dataset(location, path);
  const std::vector<hsize_t> actual = h5::dataset_dims(dataset);
  bool matches = actual.size() == dims.size();
  for (std::size_t i = 0; matches && i < dims.size(); ++i) {
    matches = dims[i] == 0 || dims[i] == actual[i];
  }
  require(matches, "dataset '" + path + "' has shape " + shape_text(actual) + ", expected " +
                       shape_text(dims));
  return h5::read_double_dataset(dataset);
}

hsize_t image_stride(hsize_t rows, hsize_t columns, hsize_t most) {
  const hsize_t longest = std::max(rows, columns);
  return longest <= most ? 1 : (longest + most - 1) / most;
}

std::vector<double> read_image_strided(hid_t location, const std::string& path, hsize_t rows,
                                       hsize_t columns, hsize_t stride) {
  h5::Handle dataset = h5::open_dataset(location, path);
  const std::vector<hsize_t> actual = h5::dataset_dims(dataset);
  require(actual.size() == 2 && actual[0] == rows && actual[1] == columns,
          "dataset '" + path + "' has shape " + shape_text(actual) + ", expected " +
              shape_text({rows, columns}));
  const hsize_t start[2] = {0, 0};
  const hsize_t step[2] = {stride, stride};
  const hsize_t count[2] = {(rows + stride - 1) / stride, (columns + stride - 1) / stride};
  h5::Handle file_space(H5Dget_space(dataset), H5Sclose);
  require(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, step, count, nullptr) >= 0,
          "dataset '" + path + "': cannot select its nodes");
  h5::Handle memory_space(H5Screate_simple(2, count, nullptr), H5Sclose);
  std::vector<double> values(static_cast<std::size_t>(count[0] * count[1]));
  require(H5Dread(dataset, H5T_NATIVE_DOUBLE, memory_space, file_space, H5P_DEFAULT,
                  values.data()) >= 0,
          "dataset '" + path + "': cannot read (truncated file?)");
  return values;
}

std::vector<std::string> read_strings(hid_t location, const std::string& path) {
  h5::Handle dataset = h5::open_dataset(location, path);
  h5::Handle type(H5Dget_type(dataset), H5Tclose);
  require(H5Tget_class(type) == H5T_STRING, "dataset '" + path + "': expected strings");
  const std::vector<hsize_t> dims = h5::dataset_dims(dataset);
  require(dims.size() == 1 && dims[0] <= 1000000, "dataset '" + path + "': expected a list");
  h5::Handle space(H5Dget_space(dataset), H5Sclose);
  std::vector<std::string> out;
  if (H5Tis_variable_str(type) > 0) {
    std::vector<char*> raw(static_cast<std::size_t>(dims[0]), nullptr);
    h5::Handle memory(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(memory, H5T_VARIABLE);
    H5Tset_cset(memory, H5Tget_cset(type));
    require(
        dims[0] == 0 || H5Dread(dataset, memory, H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()) >= 0,
        "dataset '" + path + "': cannot read");
    for (char* s : raw) {
      out.emplace_back(s ? s : "");
    }
    if (dims[0] > 0) {
      H5Dvlen_reclaim(memory, space, H5P_DEFAULT, raw.data());
    }
  } else {
    const std::size_t size = H5Tget_size(type);
    require(size >= 1 && size <= 65536, "dataset '" + path + "': unexpected string size");
    std::vector<char> raw(size * static_cast<std::size_t>(dims[0]));
    h5::Handle memory(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(memory, size);
    H5Tset_strpad(memory, H5Tget_strpad(type));
    require(
        dims[0] == 0 || H5Dread(dataset, memory, H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()) >= 0,
        "dataset '" + path + "': cannot read");
    for (hsize_t i = 0; i < dims[0]; ++i) {
      std::string s(raw.data() + i * size, size);
      s.erase(s.find_last_not_of(std::string("\0 ", 2)) + 1);
      out.push_back(s);
    }
  }
  return out;
}

nlohmann::json read_json_attribute(hid_t object, const std::string& name) {
  const std::string text = h5::read_string_attribute(object, name);
  nlohmann::json parsed = nlohmann::json::parse(text, nullptr, false);
  require(!parsed.is_discarded(),
          "attribute '" + name + "' of '" + h5::object_name(object) + "' is not valid JSON");
  return parsed;
}

std::vector<std::string> class_names(hid_t dataset) {
  std::vector<std::string> names;
  for (const std::string& entry : h5::read_string_list_attribute(dataset, "names")) {
    std::stringstream stream(entry);
    std::string name;
    while (std::getline(stream, name, ',')) {
      names.push_back(name);
    }
  }
  return names;
}

namespace {

const nlohmann::json* resolved_entry(const nlohmann::json& resolved, const char* section,
                                     const char* key) {
  if (resolved.is_object() && resolved.contains(section) && resolved[section].is_object() &&
      resolved[section].contains(key)) {
    return &resolved[section][key];
  }
  return nullptr;
}

}  // namespace

double resolved_number(const nlohmann::json& resolved, const char* section, const char* key) {
  const nlohmann::json* entry = resolved_entry(resolved, section, key);
  return entry && entry->is_number() ? entry->get<double>()
                                     : std::numeric_limits<double>::quiet_NaN();
}

std::vector<double> resolved_numbers(const nlohmann::json& resolved, const char* section,
                                     const char* key) {
  const nlohmann::json* entry = resolved_entry(resolved, section, key);
  std::vector<double> values;
  if (entry && entry->is_array()) {
    for (const nlohmann::json& value : *entry) {
      if (!value.is_number()) {
        return {};
      }
      values.push_back(value.get<double>());
    }
  }
  return values;
}

std::string resolved_text(const nlohmann::json& resolved, const char* section, const char* key,
                          const std::string& fallback) {
  const nlohmann::json* entry = resolved_entry(resolved, section, key);
  return entry && entry->is_string() ? entry->get<std::string>() : fallback;
}

}  // namespace eglider
