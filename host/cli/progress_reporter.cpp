#include "host/cli/progress_reporter.h"

#include <unistd.h>

#include <cstdio>

namespace eglider {

ProgressReporter::ProgressReporter(long long total, bool quiet)
    : total_(total),
      quiet_(quiet),
      terminal_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

void ProgressReporter::restart(long long total) {
  std::lock_guard<std::mutex> lock(mutex_);
  total_ = total;
  start_ = last_print_ = std::chrono::steady_clock::now();
}

void ProgressReporter::update(long long done) {
  // On a terminal only: a pipe or a batch job's log gets the summary, not a stream of lines.
  if (quiet_ || !terminal_)
    return;
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  const double since_print = std::chrono::duration<double>(now - last_print_).count();
  if (since_print < 0.2 && done < total_)
    return;
  last_print_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0.0 ? done / elapsed : 0.0;
  const double eta = rate > 0.0 ? (total_ - done) / rate : 0.0;
  const double fraction = total_ > 0 ? static_cast<double>(done) / total_ : 1.0;
  const int width = 30;
  const int filled = static_cast<int>(fraction * width);
  std::fprintf(stderr, "\r[%.*s%*s] %lld/%lld samples  %.3g samples/s  ETA %.0f s ", filled,
               "##############################", width - filled, "", done, total_, rate, eta);
  std::fflush(stderr);
}

void ProgressReporter::finish() {
  if (!quiet_ && terminal_)
    std::fprintf(stderr, "\n");
}

}  // namespace eglider
