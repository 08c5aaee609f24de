#pragma once
// Structure-aware HDF5 fuzzing. Mutated HDF5 bytes mostly test libhdf5's own parser (which is not
// safe on corrupt files, docs/fuzzing.md); these targets instead decode the fuzz bytes into a
// well-formed HDF5 file built with the C API, so the loader sees every key, shape, type and value
// a valid file can hold. Each expected object asks the bytes how it departs from what the loader
// wants: missing, another HDF5 type or shape, another value (NaN, infinities, huge, negative,
// off by one), another storage layout, or a junk neighbour. A zero byte means "as expected", so
// the empty input is a file the loader accepts and each mutation is a few departures from it.
//
// The file is built in memory (core driver, no backing store) and its image written to the
// target's input file in one write.
#include <hdf5.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <fuzzer/FuzzedDataProvider.h>

#include "tests/fuzz/fuzz_input_file.h"

namespace eglider::fuzz {

class StructuredFile {
 public:
  // `names`: the object and attribute names the loader looks for, plus junk; departures draw
  // names and string values from it.
  StructuredFile(const std::uint8_t* data, std::size_t size, std::vector<std::string> names);
  ~StructuredFile();
  StructuredFile(const StructuredFile&) = delete;
  StructuredFile& operator=(const StructuredFile&) = delete;

  hid_t root() const { return file_; }
  FuzzedDataProvider& bytes() { return bytes_; }

  // A small count chosen by the bytes, 0 (the expected) most of the time.
  unsigned pick(unsigned choices) {
    return bytes_.ConsumeIntegralInRange<unsigned>(0, choices - 1);
  }
  // A number near `expected`, or a special one (NaN, infinities, huge, tiny, negative, 2^53 + 1).
  double number(double expected);
  std::string text(const std::string& expected);
  const std::string& name(const std::string& expected);

  // Attributes: as expected, missing, or of another type, shape or value.
  void string_attribute(hid_t object, const std::string& name, const std::string& expected);
  void strings_attribute(hid_t object, const std::string& name,
                         const std::vector<std::string>& expected);
  void number_attribute(hid_t object, const std::string& name, double expected);
  void numbers_attribute(hid_t object, const std::string& name,
                         const std::vector<double>& expected);

  // A group (always created, perhaps under another name, so that writes into it succeed).
  hid_t group(hid_t location, const std::string& name);
  // A dataset of doubles with dims `dims` (slowest first) and values `values`; or missing, a
  // group, a dangling link, another element type, shape or layout, or values with a few changed.
  // Returns the object to put attributes on (closed by this class), or -1.
  hid_t dataset(hid_t location, const std::string& name, const std::vector<hsize_t>& dims,
                std::vector<double> values);
  // A few extra attributes, groups and datasets with names from the dictionary.
  void junk(hid_t location);

  // Closes the file and writes its image to `input`; returns the path, or "" if HDF5 could not
  // build the image (never expected for these small files).
  std::string write(InputFile& input);

 private:
  void any_attribute(hid_t object, const std::string& name);
  void write_attribute(hid_t object, const std::string& name, hid_t type, hid_t space,
                       const void* data);
  hid_t keep(hid_t id);
  std::vector<hsize_t> other_dims();

  FuzzedDataProvider bytes_;
  std::vector<std::string> names_;
  hid_t file_ = -1;
  std::vector<hid_t> open_;
};

}  // namespace eglider::fuzz
