#include "tests/support/corrupt_hdf5.h"

#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

namespace eglider::testing {
namespace {

void append_little_endian(std::vector<char>& bytes, std::uint64_t value, int size) {
  for (int i = 0; i < size; ++i)
    bytes.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}

std::size_t find(const std::vector<char>& haystack, const std::vector<char>& needle) {
  const auto at = std::search(haystack.begin(), haystack.end(), needle.begin(), needle.end());
  if (at == haystack.end())
    throw std::runtime_error("corrupt_hdf5: the written file has an unexpected layout");
  return static_cast<std::size_t>(at - haystack.begin());
}

}  // namespace

void write_hdf5_with_corrupt_heap_index(const std::string& path, const std::string& name,
                                        const std::string& value) {
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attribute = H5Acreate2(file, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  const char* text = value.c_str();
  const herr_t written = H5Awrite(attribute, type, &text);
  H5Aclose(attribute);
  H5Sclose(space);
  H5Tclose(type);
  H5Fclose(file);
  if (file < 0 || written < 0)
    throw std::runtime_error("corrupt_hdf5: cannot write '" + path + "'");

  std::vector<char> bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  // The string's global heap collection starts with its signature "GCOL"; the attribute's value
  // refers to it as (length: 4 bytes, collection address: 8 bytes, object index: 4 bytes), the
  // string being the collection's first object, index 1.
  const std::size_t collection = find(bytes, {'G', 'C', 'O', 'L'});
  std::vector<char> reference;
  append_little_endian(reference, value.size(), 4);
  append_little_endian(reference, collection, 8);
  append_little_endian(reference, 1, 4);
  const std::size_t index_at = find(bytes, reference) + 12;
  const std::uint32_t far_index = std::uint32_t{1} << 30;
  for (int i = 0; i < 4; ++i)
    bytes[index_at + i] = static_cast<char>((far_index >> (8 * i)) & 0xff);
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

int signal_reading_string_attribute(const std::string& path, const std::string& name) {
  const pid_t child = fork();
  if (child == 0) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t attribute = H5Aopen(file, name.c_str(), H5P_DEFAULT);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    H5Tset_cset(type, H5Tget_cset(H5Aget_type(attribute)));
    char* text = nullptr;
    H5Aread(attribute, type, &text);
    _exit(0);
  }
  int status = 0;
  if (child < 0 || waitpid(child, &status, 0) != child)
    throw std::runtime_error("corrupt_hdf5: cannot run a reading process");
  return WIFSIGNALED(status) ? WTERMSIG(status) : 0;
}

}  // namespace eglider::testing
