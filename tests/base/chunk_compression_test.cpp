// Chunks compressed on the host threads (write_rows_compressed) against HDF5's own filter
// pipeline: a file written each way reads back the same values, through the library's ordinary
// decompression, for doubles and int32, one and three columns, a partial last chunk and rows
// that do not start a chunk (which take the library's path).
#include <catch2/catch.hpp>

#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "host/base/chunk_compression.h"
#include "host/base/hdf5.h"

namespace eglider {
namespace {

struct Case {
  hid_t file_type, memory_type;
  hsize_t rows, columns, chunk_rows;
};

template <class T>
std::vector<T> values(size_t n) {
  std::mt19937_64 rng(3);
  std::vector<T> v(n);
  if constexpr (std::is_floating_point_v<T>) {
    std::normal_distribution<T> d(0.0, 1e3);
    for (T& x : v)
      x = d(rng);
    v[1] = std::numeric_limits<T>::quiet_NaN();
    v[2] = -std::numeric_limits<T>::infinity();
  } else {
    std::uniform_int_distribution<T> d(-3, 6);
    for (T& x : v)
      x = d(rng);
  }
  return v;
}

// Writes `data` into a new dataset of `file`, in the given row ranges, each way.
template <class T>
std::vector<T> write_and_read(const std::string& path, const Case& c, const std::vector<T>& data,
                              const std::vector<std::pair<hsize_t, hsize_t>>& ranges,
                              bool compressed_by_eglider) {
  {
    h5::Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    REQUIRE(file.valid());
    h5::Handle d = h5::create_row_dataset(file, "x", c.file_type, c.rows, c.columns, c.chunk_rows);
    for (const auto& [first, count] : ranges) {
      const T* rows = data.data() + first * c.columns;
      if (compressed_by_eglider)
        h5::write_rows_compressed(d, first, count, rows);
      else
        h5::write_rows(d, c.memory_type, first, count, rows);
    }
  }
  h5::Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  h5::Handle d(H5Dopen2(file, "x", H5P_DEFAULT), H5Dclose);
  std::vector<T> back(data.size(), T(7));
  REQUIRE(H5Dread(d, c.memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, back.data()) >= 0);
  std::remove(path.c_str());
  return back;
}

template <class T>
void check(const Case& c, const std::vector<std::pair<hsize_t, hsize_t>>& ranges) {
  const std::vector<T> data = values<T>(c.rows * c.columns);
  const std::string path = "chunk_compression_test.h5";
  const std::vector<T> ours = write_and_read(path, c, data, ranges, true);
  const std::vector<T> library = write_and_read(path, c, data, ranges, false);
  REQUIRE(ours.size() == data.size());
  size_t differences = 0;
  for (size_t i = 0; i < data.size(); ++i) {
    const bool same = std::memcmp(&ours[i], &data[i], sizeof(T)) == 0 &&
                      std::memcmp(&library[i], &data[i], sizeof(T)) == 0;
    differences += !same;
  }
  CHECK(differences == 0);
}

TEST_CASE("Chunks compressed on host threads read back as HDF5's own", "[hdf5]") {
  SECTION("doubles, one column, a partial last chunk") {
    check<double>({H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 10000, 1, 1024}, {{0, 4096}, {4096, 5904}});
  }
  SECTION("doubles, three columns") {
    check<double>({H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 5000, 3, 512}, {{0, 2048}, {2048, 2952}});
  }
  SECTION("int32, the outcome codes") {
    check<int>({H5T_STD_I32LE, H5T_NATIVE_INT, 3000, 1, 256}, {{0, 3000}});
  }
  SECTION("rows that do not start a chunk take the library's path") {
    check<double>({H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 3000, 1, 256}, {{0, 100}, {100, 2900}});
  }
}

}  // namespace
}  // namespace eglider
