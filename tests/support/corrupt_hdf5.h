#pragma once
// A corrupt HDF5 file, made at test time: a valid file written with the HDF5 C API, then damaged
// at one field found by its structure, so the test owns every byte and ships no binary blob.
#include <string>

namespace eglider::testing {

// A file whose root holds one attribute `name`, a variable-length string `value` (as eglider
// writes its `format` attribute), in which the index of the string's object in its global heap
// collection is overwritten with 2^30: the file opens, and reading the attribute makes HDF5 1.10.8
// index its heap's object table far out of bounds (H5HG_read checks the index only in debug
// builds), a SIGSEGV. HDF5 1.14 refuses the index instead ("bad heap index"). Throws
// std::runtime_error where the written file does not have the expected layout.
void write_hdf5_with_corrupt_heap_index(const std::string& path, const std::string& name,
                                        const std::string& value);

// The signal that kills a process reading the string attribute `name` of the root of `path`
// with the bare HDF5 C API (in a child of its own), 0 when the read ends normally: what the file
// does to the library, independent of eglider.
int signal_reading_string_attribute(const std::string& path, const std::string& name);

// The one line eglider gives for a file that crashed the HDF5 library with SIGSEGV.
inline std::string segfault_refusal(const std::string& path) {
  return path +
         ": the HDF5 library failed reading this file (crashed with signal 11, Segmentation "
         "fault): it is corrupt";
}

}  // namespace eglider::testing
