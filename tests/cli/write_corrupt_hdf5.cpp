// Writes the corrupt HDF5 files the CLI cases give to eglider (tests/support/corrupt_hdf5.h):
//   eglider_write_corrupt_hdf5 PATH ATTRIBUTE VALUE [PATH ATTRIBUTE VALUE ...]
#include <cstdio>
#include <exception>

#include "tests/support/corrupt_hdf5.h"

int main(int argc, char** argv) {
  if (argc < 4 || (argc - 1) % 3 != 0) {
    std::fprintf(stderr, "usage: %s PATH ATTRIBUTE VALUE [PATH ATTRIBUTE VALUE ...]\n", argv[0]);
    return 2;
  }
  try {
    for (int i = 1; i < argc; i += 3)
      eglider::testing::write_hdf5_with_corrupt_heap_index(argv[i], argv[i + 1], argv[i + 2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
