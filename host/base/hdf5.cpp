#include "host/base/hdf5.h"

#include <hdf5_hl.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "host/base/errors.h"

namespace eglider::h5 {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok)
    throw InputError(what);
}

void check_write(herr_t status, const std::string& what) {
  if (status < 0)
    throw std::runtime_error("HDF5: failed to " + what);
}

Handle attribute(hid_t object, const std::string& name) {
  require(has_attribute(object, name),
          "attribute '" + name + "' missing on '" + object_name(object) + "'");
  Handle a(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose);
  require(a.valid(), "cannot open attribute '" + name + "' of '" + object_name(object) + "'");
  return a;
}

hssize_t element_count(hid_t space) {
  return H5Sget_simple_extent_npoints(space);
}

std::vector<std::string> read_strings(hid_t attr, const std::string& what) {
  Handle type(H5Aget_type(attr), H5Tclose);
  require(H5Tget_class(type) == H5T_STRING, what + ": expected a string attribute");
  Handle space(H5Aget_space(attr), H5Sclose);
  const hssize_t count = element_count(space);
  require(count >= 1 && count <= 1024, what + ": unexpected number of strings");
  std::vector<std::string> out;
  if (H5Tis_variable_str(type) > 0) {
    std::vector<char*> raw(static_cast<size_t>(count), nullptr);
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem, H5T_VARIABLE);
    H5Tset_cset(mem, H5Tget_cset(type));
    require(H5Aread(attr, mem, raw.data()) >= 0, what + ": cannot read");
    for (char* s : raw)
      out.emplace_back(s ? s : "");
    H5Dvlen_reclaim(mem, space, H5P_DEFAULT, raw.data());
  } else {
    const size_t size = H5Tget_size(type);
    require(size >= 1 && size <= 65536, what + ": unexpected string size");
    std::vector<char> raw(size * static_cast<size_t>(count));
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem, size);
    // Keep the file's padding: converting h5py's NULLPAD strings to NULLTERM drops their last
    // character.
    H5Tset_strpad(mem, H5Tget_strpad(type));
    require(H5Aread(attr, mem, raw.data()) >= 0, what + ": cannot read");
    for (hssize_t i = 0; i < count; ++i) {
      std::string s(raw.data() + i * size, size);
      s.erase(s.find_last_not_of(std::string("\0 ", 2)) + 1);
      out.push_back(s);
    }
  }
  return out;
}

}  // namespace

Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    reset();
    id_ = other.id_;
    close_ = other.close_;
    other.id_ = -1;
  }
  return *this;
}

void Handle::reset() {
  if (id_ >= 0 && close_)
    close_(id_);
  id_ = -1;
}

void silence_library_errors() {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

bool is_hdf5_file(const std::string& path) {
  silence_library_errors();
  return H5Fis_hdf5(path.c_str()) > 0;
}

namespace {

Handle streamed_file_access() {
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  check_write(H5Pset_libver_bounds(fapl, H5F_LIBVER_V110, H5F_LIBVER_V110),
              "choose the HDF5 1.10 file format");
  return fapl;
}

// Opens for writing, clearing the "open for write" mark a killed writer leaves in a 1.10
// superblock: the library's own switch behind `h5clear -s`. A live writer still holds its lock
// on the file, so this cannot open a file that is being written.
Handle open_clearing_status_flags(const std::string& path) {
  const Handle fapl = streamed_file_access();
  hbool_t clear_status_flags = 1;
  H5Pset(fapl, "clear_status_flags", &clear_status_flags);
  return Handle(H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl), H5Fclose);
}

}  // namespace

Handle open_file_read(const std::string& path) {
  silence_library_errors();
  require(std::ifstream(path).good(), "cannot open '" + path + "'");
  require(H5Fis_hdf5(path.c_str()) > 0, "'" + path + "' is not an HDF5 file");
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid())
    file = open_clearing_status_flags(path);
  require(file.valid(), "cannot open HDF5 file '" + path +
                            "' (truncated, damaged, or being written by a running eglider?)");
  return file;
}

Handle create_streamed_file(const std::string& path) {
  silence_library_errors();
  const Handle fapl = streamed_file_access();
  Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), H5Fclose);
  if (!file.valid())
    throw InputError("cannot create HDF5 file '" + path + "'");
  return file;
}

Handle open_streamed_file_update(const std::string& path) {
  silence_library_errors();
  Handle file = open_clearing_status_flags(path);
  if (!file.valid())
    throw std::runtime_error("cannot reopen '" + path + "' for writing");
  return file;
}

void flush(hid_t file) {
  check_write(H5Fflush(file, H5F_SCOPE_LOCAL), "flush the file");
}

Handle create_file(const std::string& path) {
  silence_library_errors();
  Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  if (!file.valid())
    throw InputError("cannot create HDF5 file '" + path + "'");
  return file;
}

bool link_exists(hid_t location, const std::string& path) {
  size_t start = path[0] == '/' ? 1 : 0;
  while (start <= path.size()) {
    const size_t slash = path.find('/', start);
    const std::string prefix = path.substr(0, slash == std::string::npos ? path.size() : slash);
    if (!prefix.empty() && prefix != "/" && H5Lexists(location, prefix.c_str(), H5P_DEFAULT) <= 0)
      return false;
    if (slash == std::string::npos)
      break;
    start = slash + 1;
  }
  return true;
}

Handle open_group(hid_t location, const std::string& path) {
  require(link_exists(location, path), "group '" + path + "' missing");
  Handle g(H5Gopen2(location, path.c_str(), H5P_DEFAULT), H5Gclose);
  require(g.valid(), "'" + path + "' is not a group");
  return g;
}

Handle create_group(hid_t location, const std::string& name) {
  Handle g(H5Gcreate2(location, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  if (!g.valid())
    throw std::runtime_error("HDF5: failed to create group '" + name + "'");
  return g;
}

Handle open_dataset(hid_t location, const std::string& path) {
  require(link_exists(location, path), "dataset '" + path + "' missing");
  Handle d(H5Dopen2(location, path.c_str(), H5P_DEFAULT), H5Dclose);
  require(d.valid(), "'" + path + "' is not a dataset");
  return d;
}

bool is_group(hid_t location, const std::string& path) {
  if (!link_exists(location, path))
    return false;
  Handle object(H5Oopen(location, path.c_str(), H5P_DEFAULT), H5Oclose);
  return object.valid() && H5Iget_type(object) == H5I_GROUP;
}

std::vector<std::string> child_names(hid_t group) {
  H5G_info_t info;
  require(H5Gget_info(group, &info) >= 0, "cannot list '" + object_name(group) + "'");
  require(info.nlinks <= 100000, "'" + object_name(group) + "' has too many members");
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t size =
        H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    require(size >= 0, "cannot list '" + object_name(group) + "'");
    std::string name(static_cast<size_t>(size) + 1, '\0');
    H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size(),
                       H5P_DEFAULT);
    name.resize(static_cast<size_t>(size));
    names.push_back(name);
  }
  return names;
}

std::string object_name(hid_t object) {
  const ssize_t size = H5Iget_name(object, nullptr, 0);
  if (size <= 0)
    return "?";
  std::string name(static_cast<size_t>(size) + 1, '\0');
  H5Iget_name(object, name.data(), name.size());
  name.resize(static_cast<size_t>(size));
  return name;
}

bool has_attribute(hid_t object, const std::string& name) {
  return H5Aexists(object, name.c_str()) > 0;
}

std::string read_string_attribute(hid_t object, const std::string& name) {
  Handle a = attribute(object, name);
  const auto strings = read_strings(a, "attribute '" + name + "' of '" + object_name(object) + "'");
  require(strings.size() == 1,
          "attribute '" + name + "' of '" + object_name(object) + "': expected one string");
  return strings[0];
}

std::vector<std::string> read_string_list_attribute(hid_t object, const std::string& name) {
  Handle a = attribute(object, name);
  return read_strings(a, "attribute '" + name + "' of '" + object_name(object) + "'");
}

std::vector<double> read_double_vector_attribute(hid_t object, const std::string& name) {
  Handle a = attribute(object, name);
  const std::string what = "attribute '" + name + "' of '" + object_name(object) + "'";
  Handle type(H5Aget_type(a), H5Tclose);
  const H5T_class_t cls = H5Tget_class(type);
  require(cls == H5T_FLOAT || cls == H5T_INTEGER, what + ": expected a number");
  Handle space(H5Aget_space(a), H5Sclose);
  const hssize_t count = element_count(space);
  require(count >= 1 && count <= 1024, what + ": unexpected number of values");
  std::vector<double> values(static_cast<size_t>(count));
  require(H5Aread(a, H5T_NATIVE_DOUBLE, values.data()) >= 0, what + ": cannot read");
  return values;
}

double read_double_attribute(hid_t object, const std::string& name) {
  const auto values = read_double_vector_attribute(object, name);
  require(values.size() == 1,
          "attribute '" + name + "' of '" + object_name(object) + "': expected one number");
  return values[0];
}

std::vector<hsize_t> dataset_dims(hid_t dataset) {
  Handle space(H5Dget_space(dataset), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space);
  require(rank >= 0 && rank <= 8, "'" + object_name(dataset) + "': unsupported rank");
  std::vector<hsize_t> dims(static_cast<size_t>(rank));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  return dims;
}

std::vector<double> read_double_dataset(hid_t dataset) {
  const std::string what = "dataset '" + object_name(dataset) + "'";
  Handle type(H5Dget_type(dataset), H5Tclose);
  const H5T_class_t cls = H5Tget_class(type);
  require(cls == H5T_FLOAT || cls == H5T_INTEGER, what + ": expected numbers");
  Handle space(H5Dget_space(dataset), H5Sclose);
  std::vector<double> values(static_cast<size_t>(element_count(space)));
  require(H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) >= 0,
          what + ": cannot read (truncated file?)");
  return values;
}

void write_string_attribute(hid_t object, const std::string& name, const std::string& value) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  const char* data = value.c_str();
  check_write(a.valid() ? H5Awrite(a, type, &data) : -1, "write attribute '" + name + "'");
}

void write_double_vector_attribute(hid_t object, const std::string& name,
                                   const std::vector<double>& values) {
  const hsize_t count = values.size();
  Handle space(H5Screate_simple(1, &count, nullptr), H5Sclose);
  Handle a(H5Acreate2(object, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT),
           H5Aclose);
  check_write(a.valid() ? H5Awrite(a, H5T_NATIVE_DOUBLE, values.data()) : -1,
              "write attribute '" + name + "'");
}

void write_double_attribute(hid_t object, const std::string& name, double value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(H5Acreate2(object, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT),
           H5Aclose);
  check_write(a.valid() ? H5Awrite(a, H5T_NATIVE_DOUBLE, &value) : -1,
              "write attribute '" + name + "'");
}

void write_int_vector_attribute(hid_t object, const std::string& name,
                                const std::vector<long long>& values) {
  const hsize_t count = values.size();
  Handle space(H5Screate_simple(1, &count, nullptr), H5Sclose);
  Handle a(H5Acreate2(object, name.c_str(), H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT),
           H5Aclose);
  check_write(a.valid() ? H5Awrite(a, H5T_NATIVE_LLONG, values.data()) : -1,
              "write attribute '" + name + "'");
}

Handle write_double_dataset(hid_t location, const std::string& name,
                            const std::vector<hsize_t>& dims, const double* data) {
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  Handle plist(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  hsize_t total = 1;
  for (hsize_t d : dims)
    total *= d;
  if (total >= 4096) {
    // Chunks of about 1 MiB along the slowest axis: compressible, and far below HDF5's 4 GiB cap.
    std::vector<hsize_t> chunk = dims;
    const hsize_t slice = total / dims[0];
    chunk[0] = std::max<hsize_t>(1, std::min<hsize_t>(dims[0], (1u << 17) / slice));
    H5Pset_chunk(plist, static_cast<int>(chunk.size()), chunk.data());
    H5Pset_deflate(plist, 4);
  }
  Handle d(
      H5Dcreate2(location, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, plist, H5P_DEFAULT),
      H5Dclose);
  check_write(d.valid() ? H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) : -1,
              "write dataset '" + name + "'");
  return d;
}

Handle write_int_dataset(hid_t location, const std::string& name, const std::vector<hsize_t>& dims,
                         const int* data) {
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  Handle d(H5Dcreate2(location, name.c_str(), H5T_STD_I32LE, space, H5P_DEFAULT, H5P_DEFAULT,
                      H5P_DEFAULT),
           H5Dclose);
  check_write(d.valid() ? H5Dwrite(d, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) : -1,
              "write dataset '" + name + "'");
  return d;
}

Handle create_row_dataset(hid_t location, const std::string& name, hid_t type, hsize_t rows,
                          hsize_t columns, hsize_t chunk_rows) {
  const int rank = columns == 1 ? 1 : 2;
  const hsize_t dims[2] = {rows, columns};
  const hsize_t chunk[2] = {std::max<hsize_t>(1, std::min(rows, chunk_rows)), columns};
  Handle space(H5Screate_simple(rank, dims, nullptr), H5Sclose);
  Handle plist(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_chunk(plist, rank, chunk);
  // Byte shuffle, then the fastest deflate: per-sample doubles compress about as well as with
  // deflate 4 alone at a third of the time, and compression is what limits a streamed run.
  H5Pset_shuffle(plist);
  H5Pset_deflate(plist, 1);
  // No chunk cache: every chunk goes to the file when it is written, never later.
  Handle access(H5Pcreate(H5P_DATASET_ACCESS), H5Pclose);
  H5Pset_chunk_cache(access, 0, 0, 1.0);
  Handle d(H5Dcreate2(location, name.c_str(), type, space, H5P_DEFAULT, plist, access), H5Dclose);
  check_write(d.valid() ? 0 : -1, "create dataset '" + name + "'");
  return d;
}

namespace {

// The file and memory selections of rows [first, first + count) of `dataset`.
std::pair<Handle, Handle> row_selection(hid_t dataset, hsize_t first, hsize_t count) {
  Handle file_space(H5Dget_space(dataset), H5Sclose);
  hsize_t dims[2] = {0, 1};
  const int rank = H5Sget_simple_extent_dims(file_space, dims, nullptr);
  const hsize_t start[2] = {first, 0};
  const hsize_t size[2] = {count, rank == 2 ? dims[1] : 1};
  H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, size, nullptr);
  Handle memory_space(H5Screate_simple(rank, size, nullptr), H5Sclose);
  return {std::move(file_space), std::move(memory_space)};
}

}  // namespace

void write_rows(hid_t dataset, hid_t memory_type, hsize_t first, hsize_t count, const void* data) {
  const auto [file_space, memory_space] = row_selection(dataset, first, count);
  check_write(H5Dwrite(dataset, memory_type, memory_space, file_space, H5P_DEFAULT, data),
              "write rows of '" + object_name(dataset) + "'");
}

void read_rows(hid_t dataset, hid_t memory_type, hsize_t first, hsize_t count, void* data) {
  const auto [file_space, memory_space] = row_selection(dataset, first, count);
  require(H5Dread(dataset, memory_type, memory_space, file_space, H5P_DEFAULT, data) >= 0,
          "dataset '" + object_name(dataset) + "': cannot read (truncated file?)");
}

void copy_stored_chunk(hid_t from, hid_t to, hsize_t first_row) {
  const hsize_t offset[2] = {first_row, 0};
  hsize_t bytes = 0;
  require(H5Dget_chunk_storage_size(from, offset, &bytes) >= 0 && bytes > 0,
          "dataset '" + object_name(from) + "': chunk at row " + std::to_string(first_row) +
              " missing");
  std::vector<unsigned char> data(static_cast<size_t>(bytes));
  uint32_t filters = 0;
  require(H5Dread_chunk(from, H5P_DEFAULT, offset, &filters, data.data()) >= 0,
          "dataset '" + object_name(from) + "': cannot read the chunk at row " +
              std::to_string(first_row));
  check_write(H5Dwrite_chunk(to, H5P_DEFAULT, filters, offset, data.size(), data.data()),
              "copy a chunk of '" + object_name(to) + "'");
}

void set_double_attribute(hid_t object, const std::string& name, double value) {
  if (!has_attribute(object, name)) {
    write_double_attribute(object, name, value);
    return;
  }
  Handle a(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose);
  check_write(a.valid() ? H5Awrite(a, H5T_NATIVE_DOUBLE, &value) : -1,
              "write attribute '" + name + "'");
}

void set_string_attribute(hid_t object, const std::string& name, const std::string& value) {
  if (has_attribute(object, name))
    check_write(H5Adelete(object, name.c_str()), "replace attribute '" + name + "'");
  write_string_attribute(object, name, value);
}

void copy_attributes(hid_t from, hid_t to) {
  H5O_info_t info;
  check_write(H5Oget_info(from, &info), "list the attributes of '" + object_name(from) + "'");
  for (hsize_t i = 0; i < info.num_attrs; ++i) {
    Handle a(H5Aopen_by_idx(from, ".", H5_INDEX_NAME, H5_ITER_INC, i, H5P_DEFAULT, H5P_DEFAULT),
             H5Aclose);
    const ssize_t length = H5Aget_name(a, 0, nullptr);
    std::string name(static_cast<size_t>(std::max<ssize_t>(length, 0)) + 1, '\0');
    H5Aget_name(a, name.size(), name.data());
    name.resize(static_cast<size_t>(std::max<ssize_t>(length, 0)));
    Handle type(H5Aget_type(a), H5Tclose);
    Handle memory_type(H5Tget_native_type(type, H5T_DIR_ASCEND), H5Tclose);
    Handle space(H5Aget_space(a), H5Sclose);
    std::vector<char> data(H5Tget_size(memory_type) *
                           static_cast<size_t>(H5Sget_simple_extent_npoints(space)));
    check_write(H5Aread(a, memory_type, data.data()), "read attribute '" + name + "'");
    if (has_attribute(to, name))
      H5Adelete(to, name.c_str());
    Handle copy(H5Acreate2(to, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    const herr_t written = copy.valid() ? H5Awrite(copy, memory_type, data.data()) : -1;
    if (H5Tdetect_class(memory_type, H5T_VLEN) > 0 || H5Tis_variable_str(memory_type) > 0)
      H5Dvlen_reclaim(memory_type, space, H5P_DEFAULT, data.data());
    check_write(written, "copy attribute '" + name + "'");
  }
}

void copy_object(hid_t from, const std::string& name, hid_t to) {
  check_write(H5Ocopy(from, name.c_str(), to, name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
              "copy '" + name + "'");
}

void remove_link(hid_t location, const std::string& name) {
  if (H5Lexists(location, name.c_str(), H5P_DEFAULT) > 0)
    check_write(H5Ldelete(location, name.c_str(), H5P_DEFAULT), "remove '" + name + "'");
}

void attach_dimension_scale(hid_t dataset, hid_t scale, const std::string& name, unsigned axis) {
  check_write(H5DSset_scale(scale, name.c_str()), "make dimension scale '" + name + "'");
  check_write(H5DSattach_scale(dataset, scale, axis), "attach dimension scale '" + name + "'");
}

Handle open_file_update(const std::string& path) {
  silence_library_errors();
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose);
  if (!file.valid())
    throw std::runtime_error("cannot reopen '" + path + "' for writing");
  return file;
}

}  // namespace eglider::h5
