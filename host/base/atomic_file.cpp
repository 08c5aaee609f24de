#include "host/base/atomic_file.h"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "host/base/errors.h"

namespace eglider {

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), temporary_path_(path_ + ".partial") {
  require_writable(path_);
  out_.open(temporary_path_, std::ios::out | std::ios::trunc);
  if (!out_) {
    throw InputError("cannot write '" + path_ + "': " + std::strerror(errno));
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(temporary_path_.c_str());
  }
}

void AtomicFile::commit() {
  out_.flush();
  out_.close();
  if (!out_ || std::rename(temporary_path_.c_str(), path_.c_str()) != 0) {
    std::remove(temporary_path_.c_str());
    throw std::runtime_error("failed writing '" + path_ + "': " + std::strerror(errno));
  }
  committed_ = true;
}

void require_writable(const std::string& path) {
  // A directory would only fail at the final rename, after the whole run.
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw InputError("cannot write '" + path + "': it is a directory; give a file name");
  const std::string partial = path + ".partial";
  std::FILE* probe = std::fopen(partial.c_str(), "wb");
  if (!probe)
    throw InputError("cannot write '" + path + "': " + std::strerror(errno));
  std::fclose(probe);
  std::remove(partial.c_str());
}

void write_via_partial(const std::string& path,
                       const std::function<void(const std::string& partial_path)>& write) {
  require_writable(path);
  const std::string partial = path + ".partial";
  try {
    write(partial);
  } catch (...) {
    std::remove(partial.c_str());
    throw;
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    std::remove(partial.c_str());
    throw InputError("cannot write '" + path + "': " + std::strerror(errno));
  }
}

std::string utc_timestamp() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
}

}  // namespace eglider
