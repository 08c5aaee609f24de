#pragma once
// Writes a file through a temporary sibling renamed into place on commit(), so an interrupted or
// failed run never leaves a file that looks complete.
#include <fstream>
#include <functional>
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

// InputError "cannot write 'path': reason" when `path` is a directory or `path`.partial cannot
// be created: long runs call
// it before they start, so a bad --out fails in a second rather than after the run.
void require_writable(const std::string& path);

// For writers that need a path rather than a stream (HDF5): `write` fills `path`.partial, which
// is renamed to `path` on success and removed on any failure. The rename failing is an
// InputError naming `path`.
void write_via_partial(const std::string& path,
                       const std::function<void(const std::string& partial_path)>& write);

// Now, as ISO 8601 UTC ("2026-12-13T21:58:29Z"), for the created_utc attribute of outputs.
std::string utc_timestamp();

}  // namespace eglider
