#pragma once
// A field file declares its grid by the extents of its datasets, which cost nothing to claim: a
// chunked dataset of 2^28 nodes whose chunks were never written fits in a file of a few KB, and
// reading it would allocate gigabytes of fill values. Before anything is allocated, each dataset
// must hold the values it declares: this checks the declared extent against storage HDF5 has
// actually allocated in the file.
#include <hdf5.h>

#include <string>

namespace eglider {

// InputError naming the dataset and the numbers unless the dataset's stored data can hold every
// one of its declared values: contiguous or compact data of at least values x element size bytes
// (and no more than the file's size), or chunked data with enough allocated chunks to cover
// every value (a sound bound under any compression filter: a chunk covers at most its extent).
void require_stored_values(hid_t dataset, const std::string& name);

}  // namespace eglider
