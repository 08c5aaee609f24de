#pragma once
// The loaders of file formats take a path, not bytes: each fuzz input is written to one fixed
// file in a directory of this process's own, so parallel fuzzing jobs never share a file and the
// directory does not fill up. HDF5's own error-stack printing is turned off once, as eglider's
// commands do: a rejected input is an InputError, not a page of library diagnostics.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

#include "host/base/hdf5.h"

namespace eglider::fuzz {

class InputFile {
 public:
  explicit InputFile(const std::string& name) {
    h5::silence_library_errors();
    dir_ = std::filesystem::temp_directory_path() /
           ("eglider-fuzz-" + std::to_string(static_cast<long long>(getpid())));
    std::filesystem::create_directories(dir_);
    path_ = (dir_ / name).string();
  }
  ~InputFile() {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  // Replaces the file's content with the input; aborts (a harness fault, not a finding) if the
  // temp directory cannot be written.
  const std::string& write(const std::uint8_t* data, std::size_t size) {
    std::FILE* file = std::fopen(path_.c_str(), "wb");
    if (file == nullptr || (size > 0 && std::fwrite(data, 1, size, file) != size) ||
        std::fclose(file) != 0) {
      std::perror(path_.c_str());
      std::abort();
    }
    return path_;
  }

 private:
  std::filesystem::path dir_;
  std::string path_;
};

}  // namespace eglider::fuzz
