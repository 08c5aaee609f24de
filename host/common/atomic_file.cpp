#include "host/common/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "host/common/errors.h"

namespace eglider {

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), temporary_path_(path_ + ".partial") {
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

}  // namespace eglider
