#include "fields/formats/stored_values.h"

#include <algorithm>
#include <vector>

#include <fmt/format.h>

#include "host/base/errors.h"
#include "host/base/hdf5.h"

namespace eglider {
namespace {

[[noreturn]] void fail_storage(const std::string& name, hsize_t declared, const std::string& held) {
  throw InputError(fmt::format(
      "dataset '{}' declares {} values but the file holds {} (truncated, or written without its "
      "data)",
      name, declared, held));
}

}  // namespace

void require_stored_values(hid_t dataset, const std::string& name) {
  const h5::Handle space(H5Dget_space(dataset), H5Sclose);
  const hssize_t points = H5Sget_simple_extent_npoints(space);
  if (points < 0)
    throw InputError(fmt::format("dataset '{}': cannot read its extent", name));
  const hsize_t declared = static_cast<hsize_t>(points);
  if (declared == 0)
    return;
  const h5::Handle type(H5Dget_type(dataset), H5Tclose);
  const h5::Handle create(H5Dget_create_plist(dataset), H5Pclose);
  const size_t element_bytes = H5Tget_size(type);
  if (!type.valid() || !create.valid() || element_bytes == 0)
    throw InputError(fmt::format("dataset '{}': cannot read its type or layout", name));

  if (H5Pget_layout(create) != H5D_CHUNKED) {
    const h5::Handle file(H5Iget_file_id(dataset), H5Fclose);
    hsize_t file_bytes = 0;
    if (H5Fget_filesize(file, &file_bytes) < 0)
      throw InputError(fmt::format("dataset '{}': cannot read the file's size", name));
    const hsize_t stored_bytes = H5Dget_storage_size(dataset);
    const hsize_t held = std::min(stored_bytes, file_bytes) / element_bytes;
    if (held < declared) {
      fail_storage(name, declared,
                   fmt::format("at most {} ({} bytes of stored data of {} bytes a value, in a "
                               "file of {} bytes)",
                               held, stored_bytes, element_bytes, file_bytes));
    }
    return;
  }
  const int rank = H5Pget_chunk(create, 0, nullptr);
  std::vector<hsize_t> chunk(rank > 0 ? static_cast<size_t>(rank) : 0);
  if (rank <= 0 || H5Pget_chunk(create, rank, chunk.data()) != rank)
    throw InputError(fmt::format("dataset '{}': cannot read its chunk layout", name));
  // HDF5 has no chunk index to count until a chunk is written.
  hsize_t chunks = 0;
  if (H5Dget_storage_size(dataset) > 0 && H5Dget_num_chunks(dataset, space, &chunks) < 0)
    throw InputError(fmt::format("dataset '{}': cannot count its chunks", name));
  hsize_t per_chunk = 1;
  for (hsize_t extent : chunk)
    per_chunk *= extent;
  // Divide rather than multiply: chunks x per_chunk may overflow for a hostile layout.
  if (chunks == 0 || (declared - 1) / per_chunk >= chunks) {
    fail_storage(name, declared,
                 fmt::format("at most {} ({} chunks of {} values written)", chunks * per_chunk,
                             chunks, per_chunk));
  }
}

}  // namespace eglider
