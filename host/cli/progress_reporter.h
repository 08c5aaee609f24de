#pragma once
// Progress of a long run on stderr: a redrawn bar (samples, samples/s, ETA) on a terminal;
// nothing in a pipe or log, or when quiet.
#include <chrono>
#include <mutex>

namespace eglider {

class ProgressReporter {
 public:
  ProgressReporter(long long total, bool quiet);
  // Starts over with `total` samples to go: a resumed run counts only what it runs itself.
  void restart(long long total);
  void update(long long done);
  void finish();

 private:
  long long total_;
  bool quiet_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
  std::mutex mutex_;
};

}  // namespace eglider
