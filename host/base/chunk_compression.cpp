#include "host/base/chunk_compression.h"

#include <zlib.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "host/base/hdf5.h"

namespace eglider::h5 {
namespace {

constexpr int kDeflateLevel = 1;  // create_row_dataset's

struct Layout {
  hsize_t rows = 0, columns = 1, chunk_rows = 0;
  size_t element_bytes = 0;
  hid_t memory_type = -1;
};

// The dataset's shape and chunks, when its pipeline is exactly shuffle + deflate 1 on a
// little-endian double or int32 type; false otherwise.
bool shuffle_deflate_layout(hid_t dataset, Layout* layout) {
  Handle plist(H5Dget_create_plist(dataset), H5Pclose);
  Handle type(H5Dget_type(dataset), H5Tclose);
  Handle space(H5Dget_space(dataset), H5Sclose);
  if (!plist.valid() || !type.valid() || !space.valid() || H5Pget_nfilters(plist) != 2)
    return false;
  unsigned flags = 0, level = 0;
  size_t shuffle_values = 0, deflate_values = 1;
  const H5Z_filter_t first =
      H5Pget_filter2(plist, 0, &flags, &shuffle_values, nullptr, 0, nullptr, nullptr);
  const H5Z_filter_t second =
      H5Pget_filter2(plist, 1, &flags, &deflate_values, &level, 0, nullptr, nullptr);
  if (first != H5Z_FILTER_SHUFFLE || second != H5Z_FILTER_DEFLATE || level != kDeflateLevel)
    return false;
  if (H5Tequal(type, H5T_IEEE_F64LE) > 0) {
    layout->memory_type = H5T_NATIVE_DOUBLE;
  } else if (H5Tequal(type, H5T_STD_I32LE) > 0) {
    layout->memory_type = H5T_NATIVE_INT;
  } else {
    return false;
  }
  // Memory and file bytes are the same only on a little-endian host.
  if (H5Tget_order(layout->memory_type) != H5T_ORDER_LE)
    return false;
  layout->element_bytes = H5Tget_size(type);
  hsize_t dims[2] = {0, 1}, chunk[2] = {0, 1};
  const int rank = H5Sget_simple_extent_dims(space, dims, nullptr);
  if (rank < 1 || rank > 2 || H5Pget_chunk(plist, rank, chunk) != rank || chunk[1] != dims[1])
    return false;
  layout->rows = dims[0];
  layout->columns = rank == 2 ? dims[1] : 1;
  layout->chunk_rows = chunk[0];
  return layout->chunk_rows > 0;
}

// HDF5's shuffle filter: byte j of element i goes to position j * n + i.
void shuffle_bytes(const unsigned char* in, size_t elements, size_t element_bytes,
                   unsigned char* out) {
  for (size_t i = 0; i < elements; ++i)
    for (size_t j = 0; j < element_bytes; ++j)
      out[j * elements + i] = in[i * element_bytes + j];
}

struct CompressedChunk {
  std::vector<unsigned char> bytes;
  bool ok = false;
};

}  // namespace

void write_rows_compressed(hid_t dataset, hsize_t first, hsize_t count, const void* data) {
  Layout l;
  const bool whole_chunks = shuffle_deflate_layout(dataset, &l) && first % l.chunk_rows == 0 &&
                            (count % l.chunk_rows == 0 || first + count == l.rows) &&
                            first + count <= l.rows;
  if (!whole_chunks) {
    write_rows(dataset, l.memory_type >= 0 ? l.memory_type : H5T_NATIVE_DOUBLE, first, count, data);
    return;
  }
  const size_t row_bytes = l.columns * l.element_bytes;
  const size_t chunk_bytes = l.chunk_rows * row_bytes;
  const size_t chunks = static_cast<size_t>((count + l.chunk_rows - 1) / l.chunk_rows);
  std::vector<CompressedChunk> compressed(chunks);
  std::atomic<size_t> next{0};
  const auto work = [&] {
    std::vector<unsigned char> padded(chunk_bytes), shuffled(chunk_bytes);
    for (size_t c = next++; c < chunks; c = next++) {
      const hsize_t rows = std::min<hsize_t>(l.chunk_rows, count - c * l.chunk_rows);
      // A chunk past the dataset's end is stored whole, its rows beyond the end zero (HDF5's
      // default fill value), as the library's own write path stores it.
      std::fill(padded.begin(), padded.end(), 0);
      std::memcpy(padded.data(), static_cast<const unsigned char*>(data) + c * chunk_bytes,
                  rows * row_bytes);
      shuffle_bytes(padded.data(), chunk_bytes / l.element_bytes, l.element_bytes, shuffled.data());
      uLongf size = compressBound(static_cast<uLong>(chunk_bytes));
      compressed[c].bytes.resize(size);
      compressed[c].ok = compress2(compressed[c].bytes.data(), &size, shuffled.data(),
                                   static_cast<uLong>(chunk_bytes), kDeflateLevel) == Z_OK;
      compressed[c].bytes.resize(size);
    }
  };
  const size_t threads =
      std::min<size_t>(chunks, std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t)
    pool.emplace_back(work);
  work();
  for (std::thread& t : pool)
    t.join();
  for (size_t c = 0; c < chunks; ++c) {
    if (!compressed[c].ok)
      throw std::runtime_error("zlib could not compress a chunk of '" + object_name(dataset) + "'");
    const hsize_t offset[2] = {first + c * l.chunk_rows, 0};
    // Filter mask 0: every filter of the pipeline was applied.
    if (H5Dwrite_chunk(dataset, H5P_DEFAULT, 0, offset, compressed[c].bytes.size(),
                       compressed[c].bytes.data()) < 0) {
      throw std::runtime_error("HDF5: failed to write a compressed chunk of '" +
                               object_name(dataset) + "'");
    }
  }
}

}  // namespace eglider::h5
