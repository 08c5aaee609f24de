#pragma once
// The per-sample datasets' filters (byte shuffle, then deflate level 1) run on all host threads,
// one HDF5 chunk per task, and the compressed chunks go to the file in order through
// H5Dwrite_chunk. HDF5's own write path filters on the calling thread, one chunk after another,
// which is what limits a streamed run; the bytes a reader decompresses are the same either way.
#include <hdf5.h>

namespace eglider::h5 {

// Rows [first, first + count) of a dataset made by create_row_dataset, from `data` in the
// dataset's own (little-endian) element type. Whole chunks are compressed in parallel: `first`
// must start a chunk and `count` end one or the dataset; otherwise, or for any other filter
// pipeline, the rows go through H5Dwrite unchanged.
void write_rows_compressed(hid_t dataset, hsize_t first, hsize_t count, const void* data);

}  // namespace eglider::h5
