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

// InputError if missing or not HDF5. A file whose writer was killed while it was open (its
// superblock still says "open for write") is opened too, read-only: the streamed results file
// is valid at every commit, and this is how resume and eglider report see that.
Handle open_file_read(const std::string& path);
// A file for streamed writing (HDF5 1.10 format): datasets of fixed shape are indexed by a fixed
// array, so writing a chunk never restructures what earlier chunks committed.
Handle create_streamed_file(const std::string& path);
// Reopens a streamed file for writing, also after a kill -9 left its superblock marked open for
// write (what `h5clear -s` does); std::runtime_error when it cannot.
Handle open_streamed_file_update(const std::string& path);
// Writes what HDF5 holds in memory to the file, so the file on disk is consistent now.
void flush(hid_t file);
Handle create_file(const std::string& path);  // truncates; std::runtime_error on failure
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
// A fixed-shape dataset of `rows` x `columns` (columns 1: one-dimensional) written in row
// ranges, compressed in chunks of `chunk_rows` rows; `type` is H5T_IEEE_F64LE or H5T_STD_I32LE.
Handle create_row_dataset(hid_t location, const std::string& name, hid_t type, hsize_t rows,
                          hsize_t columns, hsize_t chunk_rows);
// Rows [first, first + count) of a dataset made by create_row_dataset (or any [rows] or
// [rows, columns] dataset), in memory type H5T_NATIVE_DOUBLE or H5T_NATIVE_INT.
void write_rows(hid_t dataset, hid_t memory_type, hsize_t first, hsize_t count, const void* data);
void read_rows(hid_t dataset, hid_t memory_type, hsize_t first, hsize_t count, void* data);
// Copies the stored (compressed) chunk that starts at row `first_row` of `from` into `to`, a
// dataset of the same shape, type, chunks and filters, without decompressing it.
void copy_stored_chunk(hid_t from, hid_t to, hsize_t first_row);
// Creates the attribute or overwrites it in place: what a resumed or repeated step writes.
void set_double_attribute(hid_t object, const std::string& name, double value);
void set_string_attribute(hid_t object, const std::string& name, const std::string& value);
// Copies every attribute of `from` onto `to`, replacing attributes of the same name.
void copy_attributes(hid_t from, hid_t to);
// Copies the object `name` (a group with all it holds, or a dataset) from one file to another.
void copy_object(hid_t from, const std::string& name, hid_t to);
// Removes the link when present, so a repeated final step can write the object again.
void remove_link(hid_t location, const std::string& name);

// Marks `scale` as a dimension scale called `name` and attaches it to axis `axis` of `dataset`.
void attach_dimension_scale(hid_t dataset, hid_t scale, const std::string& name, unsigned axis);

}  // namespace eglider::h5
