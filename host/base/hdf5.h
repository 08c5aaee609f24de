#pragma once
// Small RAII layer over the HDF5 C API (the C++ API is not thread-safe and dimension scales are
// C-HL only). Read errors throw InputError with the object's name; callers prefix the file.
#include <hdf5.h>

#include <string>
#include <vector>

namespace eglider::h5 {

class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() { reset(); }
  Handle(Handle&& other) noexcept : id_(other.id_), close_(other.close_) { other.id_ = -1; }
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  void reset();
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

// Turns off HDF5's own error-stack printing; eglider reports errors itself.
void silence_library_errors();

Handle open_file_read(const std::string& path);  // InputError if missing or not HDF5
Handle create_file(const std::string& path);     // truncates; std::runtime_error on failure
// A file just written (still at its .partial path), reopened to add to it; std::runtime_error
// when it cannot be opened for writing.
Handle open_file_update(const std::string& path);
bool is_hdf5_file(const std::string& path);

bool link_exists(hid_t location, const std::string& path);  // every component along the path
Handle open_group(hid_t location, const std::string& path);
Handle create_group(hid_t location, const std::string& name);
Handle open_dataset(hid_t location, const std::string& path);
bool is_group(hid_t location, const std::string& path);
std::vector<std::string> child_names(hid_t group);
std::string object_name(hid_t object);

bool has_attribute(hid_t object, const std::string& name);
std::string read_string_attribute(hid_t object, const std::string& name);
// A string array attribute (fixed- or variable-length strings), or a scalar string as one entry.
std::vector<std::string> read_string_list_attribute(hid_t object, const std::string& name);
double read_double_attribute(hid_t object, const std::string& name);
std::vector<double> read_double_vector_attribute(hid_t object, const std::string& name);

std::vector<hsize_t> dataset_dims(hid_t dataset);
// Reads a numeric dataset as doubles; the caller has already bounded its size.
std::vector<double> read_double_dataset(hid_t dataset);

void write_string_attribute(hid_t object, const std::string& name, const std::string& value);
void write_double_attribute(hid_t object, const std::string& name, double value);
void write_double_vector_attribute(hid_t object, const std::string& name,
                                   const std::vector<double>& values);
void write_int_vector_attribute(hid_t object, const std::string& name,
                                const std::vector<long long>& values);
Handle write_double_dataset(hid_t location, const std::string& name,
                            const std::vector<hsize_t>& dims, const double* data);
Handle write_int_dataset(hid_t location, const std::string& name, const std::vector<hsize_t>& dims,
                         const int* data);
// Marks `scale` as a dimension scale called `name` and attaches it to axis `axis` of `dataset`.
void attach_dimension_scale(hid_t dataset, hid_t scale, const std::string& name, unsigned axis);

}  // namespace eglider::h5
