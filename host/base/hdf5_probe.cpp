#include "host/base/hdf5_probe.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <fstream>
#include <new>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "host/base/errors.h"
#include "host/base/memory_limit.h"

// The sanitizer runtimes call this hook after a report; libFuzzer sets it to record the input as
// a crash. Weak: a build without sanitizers has none.
extern "C" void __sanitizer_set_death_callback(void (*callback)()) __attribute__((weak));

namespace eglider {
namespace {

using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;

// How the child tells what `read` did.
constexpr int kChildFinished = 0;
constexpr int kChildInputError = 2;
constexpr int kChildOtherError = 3;
constexpr int kChildOutOfMemory = 4;

// An exception's message, carried from the child through a pipe: one line in practice, and far
// below the pipe's buffer, so the child's write never blocks.
constexpr std::size_t kMostMessageBytes = 4096;

// Between looks at the child: short enough that a probe of a small file costs little waiting.
constexpr milliseconds kPollSlice{20};

milliseconds& base_time() {
  static milliseconds base{30'000};
  return base;
}

bool& probe_disabled() {
  static bool disabled = false;
  return disabled;
}

// Set while a probed read runs, in the child and then here: readers it calls are not probed
// again.
thread_local bool inside_probed_read = false;

class ProbedReadScope {
 public:
  ProbedReadScope() { inside_probed_read = true; }
  ~ProbedReadScope() { inside_probed_read = false; }
  ProbedReadScope(const ProbedReadScope&) = delete;
  ProbedReadScope& operator=(const ProbedReadScope&) = delete;
};

std::uint64_t file_bytes(const std::string& path) {
  struct stat info;
  return stat(path.c_str(), &info) == 0 ? static_cast<std::uint64_t>(info.st_size) : 0;
}

// The address space this process has mapped (Linux: the first field of /proc/self/statm, in
// pages); 0 where the system does not say, and the child's memory then goes unbounded.
std::uint64_t mapped_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::uint64_t pages = 0;
  if (!(statm >> pages))
    return 0;
  return pages * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
}

// Lowers the soft limit of `resource`, never above the hard one (setrlimit refuses that).
void lower_limit(int resource, rlim_t value) {
  struct rlimit limit;
  if (getrlimit(resource, &limit) != 0)
    return;
  if (limit.rlim_max != RLIM_INFINITY)
    value = std::min(value, limit.rlim_max);
  limit.rlim_cur = value;
  setrlimit(resource, &limit);
}

rlim_t whole_seconds(milliseconds time) {
  return static_cast<rlim_t>(std::max<long long>(1, (time.count() + 999) / 1000));
}

void write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t written = write(fd, text.data() + done, text.size() - done);
    if (written < 0 && errno == EINTR)
      continue;
    if (written <= 0)
      return;
    done += static_cast<std::size_t>(written);
  }
}

// The child: the fault signals do what they do by default (kill it, without a core file), so
// that no handler of the parent's (a sanitizer's, libFuzzer's) reports the fault as the parent's
// own; nothing it prints reaches the terminal; it ends in _exit, which runs no atexit handler
// (HDF5's, LeakSanitizer's) and flushes no stdio buffer it shares with the parent.
[[noreturn]] void run_child(const std::function<void()>& work, const Hdf5ProbeLimits& limits,
                            std::uint64_t parent_mapped_bytes, int message_fd) {
  inside_probed_read = true;
  sigset_t faults;
  sigemptyset(&faults);
  for (int fault : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGTRAP, SIGSYS, SIGALRM, SIGXCPU}) {
    signal(fault, SIG_DFL);
    sigaddset(&faults, fault);
  }
  sigprocmask(SIG_UNBLOCK, &faults, nullptr);
  if (__sanitizer_set_death_callback != nullptr)
    __sanitizer_set_death_callback(nullptr);
  const int null = open("/dev/null", O_WRONLY);
  if (null >= 0) {
    dup2(null, STDOUT_FILENO);
    dup2(null, STDERR_FILENO);
  }
  lower_limit(RLIMIT_CORE, 0);
  if (parent_mapped_bytes > 0)
    lower_limit(RLIMIT_AS, static_cast<rlim_t>(parent_mapped_bytes + limits.memory_bytes));
  lower_limit(RLIMIT_CPU, whole_seconds(limits.time));
  // The parent kills the child at the time limit; this covers a parent that died first.
  alarm(static_cast<unsigned>(whole_seconds(limits.time) + 1));

  int status = kChildFinished;
  std::string message;
  try {
    work();
  } catch (const InputError& e) {
    status = kChildInputError;
    message = e.what();
  } catch (const std::bad_alloc&) {
    status = kChildOutOfMemory;
  } catch (const std::exception& e) {
    status = kChildOtherError;
    message = e.what();
  } catch (...) {
    status = kChildOtherError;
  }
  write_all(message_fd, message.substr(0, kMostMessageBytes));
  _exit(status);
}

struct ChildEnd {
  int status = 0;  // as waitpid reports it
  bool timed_out = false;
  std::string message;
};

// Waits for the child, reading its message as it comes, and kills it at the time limit.
ChildEnd wait_for_child(pid_t child, int message_fd, milliseconds time) {
  ChildEnd end;
  fcntl(message_fd, F_SETFL, O_NONBLOCK);
  bool writer_open = true;
  const auto drain = [&] {
    char buffer[512];
    for (;;) {
      const ssize_t got = read(message_fd, buffer, sizeof buffer);
      if (got < 0 && errno == EINTR)
        continue;
      if (got == 0)
        writer_open = false;
      if (got <= 0)
        return;
      if (end.message.size() < kMostMessageBytes)
        end.message.append(buffer, static_cast<std::size_t>(got));
    }
  };
  const Clock::time_point deadline = Clock::now() + time;
  for (;;) {
    const pid_t waited = waitpid(child, &end.status, WNOHANG);
    if (waited == child)
      break;
    if (waited < 0 && errno != EINTR) {
      // Someone else reaped it (a SIGCHLD handler of a library): its result is lost.
      close(message_fd);
      throw std::runtime_error(std::string("lost the process reading an HDF5 file: ") +
                               std::strerror(errno));
    }
    const auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) {
      kill(child, SIGKILL);
      while (waitpid(child, &end.status, 0) < 0 && errno == EINTR) {
      }
      end.timed_out = true;
      break;
    }
    const milliseconds slice = std::min(left, kPollSlice);
    if (writer_open) {
      // Wakes when the child writes its message or exits (closing its end of the pipe).
      pollfd message{message_fd, POLLIN, 0};
      if (poll(&message, 1, static_cast<int>(slice.count())) > 0)
        drain();
    } else {
      // The pipe is closed: the child is exiting; waitpid will see it in a moment.
      const timespec pause{0, 1'000'000};
      nanosleep(&pause, nullptr);
    }
  }
  drain();
  close(message_fd);
  return end;
}

// `work` run in a child under `limits`; nothing where the system cannot make a child.
std::optional<ChildEnd> run_in_child(const std::function<void()>& work,
                                     const Hdf5ProbeLimits& limits) {
  int message_pipe[2];
  if (pipe(message_pipe) != 0)
    return std::nullopt;
  for (int fd : message_pipe)
    fcntl(fd, F_SETFD, FD_CLOEXEC);
  const std::uint64_t parent_mapped_bytes = mapped_bytes();
  const pid_t child = fork();
  if (child < 0) {
    close(message_pipe[0]);
    close(message_pipe[1]);
    return std::nullopt;
  }
  if (child == 0) {
    close(message_pipe[0]);
    run_child(work, limits, parent_mapped_bytes, message_pipe[1]);
  }
  close(message_pipe[1]);
  return wait_for_child(child, message_pipe[0], limits.time);
}

bool exited_with(const ChildEnd& end, int code) {
  return !end.timed_out && WIFEXITED(end.status) && WEXITSTATUS(end.status) == code;
}

std::string seconds_text(milliseconds time) {
  return fmt::format("{:g} s", static_cast<double>(time.count()) / 1000.0);
}

// What went wrong in the child, for the message: "crashed with signal 11, Segmentation fault".
std::string failure_text(const ChildEnd& end, const Hdf5ProbeLimits& limits) {
  if (end.timed_out || (WIFSIGNALED(end.status) && WTERMSIG(end.status) == SIGALRM))
    return "no result after " + seconds_text(limits.time);
  if (WIFSIGNALED(end.status)) {
    const int fault = WTERMSIG(end.status);
    if (fault == SIGXCPU)
      return "more than " + seconds_text(limits.time) + " of CPU time";
    return fmt::format("crashed with signal {}, {}", fault, strsignal(fault));
  }
  if (exited_with(end, kChildOutOfMemory)) {
    return fmt::format("needed more than {:.3g} GiB of memory",
                       static_cast<double>(limits.memory_bytes) / static_cast<double>(1ull << 30));
  }
  return fmt::format("stopped with exit status {}", WEXITSTATUS(end.status));
}

std::string failure_message(const std::string& subject, bool several_files, const ChildEnd& end,
                            const Hdf5ProbeLimits& limits) {
  return fmt::format("{}: the HDF5 library failed reading {} ({}): it is corrupt", subject,
                     several_files ? "one of these files" : "this file", failure_text(end, limits));
}

}  // namespace

Hdf5ProbeLimits hdf5_probe_limits(std::uint64_t file_bytes) {
  constexpr std::uint64_t kBytesPerSecond = std::uint64_t{16} << 20;
  const milliseconds time = base_time() + std::chrono::seconds(file_bytes / kBytesPerSecond);
  return {time, 2 * memory_limit_bytes() + (std::uint64_t{256} << 20)};
}

void set_hdf5_probe_base_time(milliseconds base) {
  base_time() = base;
}

void probe_hdf5_input(const std::string& path, const std::function<void()>& read,
                      const Hdf5ProbeLimits& limits) {
  if (inside_probed_read || probe_disabled())
    return;
  const std::optional<ChildEnd> end = run_in_child(read, limits);
  if (!end || exited_with(*end, kChildFinished) || exited_with(*end, kChildOtherError))
    return;
  if (exited_with(*end, kChildInputError))
    throw InputError(end->message);
  throw InputError(failure_message(path, false, *end, limits));
}

void read_hdf5_input(const std::string& path, const std::function<void()>& read) {
  if (inside_probed_read) {
    read();
    return;
  }
  probe_hdf5_input(path, read, hdf5_probe_limits(file_bytes(path)));
  const ProbedReadScope scope;
  read();
}

void run_hdf5_work_isolated(const std::vector<std::string>& inputs,
                            const std::function<void()>& work) {
  std::string subject;
  std::uint64_t bytes = 0;
  for (const std::string& path : inputs) {
    subject += (subject.empty() ? "" : ", ") + path;
    bytes += file_bytes(path);
  }
  const Hdf5ProbeLimits limits = hdf5_probe_limits(bytes);
  std::optional<ChildEnd> end;
  if (!inside_probed_read && !probe_disabled())
    end = run_in_child(work, limits);
  if (!end) {
    work();
    return;
  }
  if (exited_with(*end, kChildFinished))
    return;
  if (exited_with(*end, kChildInputError))
    throw InputError(end->message);
  if (exited_with(*end, kChildOtherError))
    throw std::runtime_error(end->message.empty() ? subject + ": failed" : end->message);
  throw InputError(failure_message(subject, inputs.size() > 1, *end, limits));
}

void disable_hdf5_probe() {
  probe_disabled() = true;
}

}  // namespace eglider
