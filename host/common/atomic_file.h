#pragma once
// Writes a file through a temporary sibling renamed into place on commit(), so an interrupted or
// failed run never leaves a file that looks complete.
#include <fstream>
#include <string>

namespace eglider {

class AtomicFile {
 public:
  // Throws InputError naming the path when it cannot be created.
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  // Flushes and renames into place; throws std::runtime_error on an I/O failure.
  void commit();

 private:
  std::string path_;
  std::string temporary_path_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace eglider
