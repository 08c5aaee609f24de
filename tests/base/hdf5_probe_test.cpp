// The HDF5 probe (host/base/hdf5_probe.h): a read runs in a child process first, and whatever
// kills the child (a signal, a hang, an allocation past its bound) is an InputError naming the
// file here, while this process goes on. The reads below stand in for HDF5's faults; the
// regression tests over corrupt HDF5 files are in tests/fields/corrupt_hdf5_test.cpp.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "host/base/errors.h"
#include "host/base/hdf5_probe.h"
#include "host/base/memory_limit.h"
#include "tests/support/temp_dir.h"

namespace eglider {
namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::Equals;
using Catch::Matchers::Message;
using std::chrono::milliseconds;

constexpr std::uint64_t kMiB = std::uint64_t{1} << 20;
const Hdf5ProbeLimits kQuick{milliseconds(5000), 256 * kMiB};

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void append_pid(const std::string& path) {
  std::ofstream(path, std::ios::app) << getpid() << "\n";
}

std::vector<long> pids_in(const std::string& path) {
  std::ifstream in(path);
  std::vector<long> pids;
  for (long pid; in >> pid;)
    pids.push_back(pid);
  return pids;
}

TEST_CASE("A read that finishes in the child is run again here, once", "[base][probe]") {
  testing::TempDir dir("eglider-probe");
  const std::string marks = dir.file("pids");
  int reads_here = 0;
  read_hdf5_input("input.h5", [&] {
    append_pid(marks);
    ++reads_here;
  });
  // The child's count stayed in the child; its mark is in the file, before this process's.
  CHECK(reads_here == 1);
  const std::vector<long> pids = pids_in(marks);
  REQUIRE(pids.size() == 2);
  CHECK(pids[0] != static_cast<long>(getpid()));
  CHECK(pids[1] == static_cast<long>(getpid()));
}

TEST_CASE("A read that crashes the child is an InputError naming the file and the signal",
          "[base][probe]") {
  int reads_here = 0;
  CHECK_THROWS_MATCHES(read_hdf5_input("broken.h5",
                                       [&] {
                                         ++reads_here;
                                         std::raise(SIGSEGV);
                                       }),
                       InputError,
                       Message("broken.h5: the HDF5 library failed reading this file (crashed "
                               "with signal 11, Segmentation fault): it is corrupt"));
  CHECK(reads_here == 0);  // never repeated here
  // This process is unharmed and probes again.
  CHECK_THROWS_WITH(probe_hdf5_input(
                        "aborts.h5", [] { std::abort(); }, kQuick),
                    Contains("aborts.h5: ") && Contains("signal 6"));
}

TEST_CASE("A read that hangs is killed at the time limit", "[base][probe]") {
  const auto start = std::chrono::steady_clock::now();
  CHECK_THROWS_MATCHES(
      probe_hdf5_input("hangs.h5", [] { std::this_thread::sleep_for(std::chrono::seconds(60)); },
                       {milliseconds(300), 256 * kMiB}),
      InputError,
      Message("hangs.h5: the HDF5 library failed reading this file (no result after 0.3 s): it "
              "is corrupt"));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(seconds >= 0.3);
  CHECK(seconds < 5.0);
}

TEST_CASE("An InputError in the child comes here with its message, without a second read",
          "[base][probe]") {
  int reads_here = 0;
  CHECK_THROWS_MATCHES(read_hdf5_input("refused.h5",
                                       [&] {
                                         ++reads_here;
                                         throw InputError("refused.h5: attribute 'format' missing");
                                       }),
                       InputError, Message("refused.h5: attribute 'format' missing"));
  CHECK(reads_here == 0);
}

TEST_CASE("Another exception in the child leaves the read to this process, which throws it",
          "[base][probe]") {
  int reads_here = 0;
  CHECK_THROWS_MATCHES(read_hdf5_input("bug.h5",
                                       [&] {
                                         ++reads_here;
                                         throw std::logic_error("a bug of the reader");
                                       }),
                       std::logic_error, Message("a bug of the reader"));
  CHECK(reads_here == 1);
}

TEST_CASE("The child's memory is bounded: an allocation past the bound is an InputError",
          "[base][probe]") {
  CHECK_THROWS_MATCHES(probe_hdf5_input("huge.h5",
                                        [] {
                                          std::vector<char> block(std::size_t{1} << 30, 1);
                                          std::printf("%d", block.back());
                                        },
                                        {milliseconds(20000), 64 * kMiB}),
                       InputError,
                       Message("huge.h5: the HDF5 library failed reading this file (needed more "
                               "than 0.0625 GiB of memory): it is corrupt"));
}

TEST_CASE("The limits grow with the file and follow the memory limit", "[base][probe]") {
  set_memory_limit_bytes(std::uint64_t{1} << 30);
  const Hdf5ProbeLimits small = hdf5_probe_limits(1000);
  CHECK(small.time == milliseconds(30'000));
  CHECK(small.memory_bytes == 2 * (std::uint64_t{1} << 30) + 256 * kMiB);
  CHECK(hdf5_probe_limits(160 * kMiB).time == milliseconds(40'000));
  set_hdf5_probe_base_time(milliseconds(3000));
  CHECK(hdf5_probe_limits(0).time == milliseconds(3000));
  set_hdf5_probe_base_time(milliseconds(30'000));
}

TEST_CASE("Readers inside a probed read are not probed again", "[base][probe]") {
  testing::TempDir dir("eglider-probe");
  const std::string marks = dir.file("pids");
  read_hdf5_input("outer.h5", [&] { read_hdf5_input("inner.h5", [&] { append_pid(marks); }); });
  // Once in the child, once here: a nested probe would have added two more processes' marks.
  const std::vector<long> pids = pids_in(marks);
  REQUIRE(pids.size() == 2);
  CHECK(pids[0] != static_cast<long>(getpid()));
  CHECK(pids[1] == static_cast<long>(getpid()));
}

TEST_CASE("Nothing the child prints reaches this process's output, nor is its buffer flushed twice",
          "[base][probe]") {
  testing::TempDir dir("eglider-probe");
  const std::string captured = dir.file("stdout_and_stderr");
  std::fflush(stdout);
  std::fflush(stderr);
  const int saved_out = dup(STDOUT_FILENO);
  const int saved_err = dup(STDERR_FILENO);
  std::FILE* file = std::fopen(captured.c_str(), "w");
  REQUIRE(file != nullptr);
  dup2(fileno(file), STDOUT_FILENO);
  dup2(fileno(file), STDERR_FILENO);
  std::fputs("pending", stdout);  // in this process's buffer when the child is made
  const auto noisy = [] {
    std::fputs("child's output\n", stdout);
    std::fflush(stdout);
    std::fputs("child's error\n", stderr);
    std::abort();
  };
  CHECK_THROWS_AS(probe_hdf5_input("noisy.h5", noisy, kQuick), InputError);
  std::fflush(stdout);
  dup2(saved_out, STDOUT_FILENO);
  dup2(saved_err, STDERR_FILENO);
  close(saved_out);
  close(saved_err);
  std::fclose(file);
  CHECK_THAT(text_of(captured), Equals("pending"));
}

TEST_CASE("Isolated work runs in the child alone, and its failures name every input",
          "[base][probe]") {
  testing::TempDir dir("eglider-probe");
  const std::string marks = dir.file("pids");
  int runs_here = 0;
  run_hdf5_work_isolated({"a.h5"}, [&] {
    append_pid(marks);
    ++runs_here;
  });
  CHECK(runs_here == 0);
  const std::vector<long> pids = pids_in(marks);
  REQUIRE(pids.size() == 1);
  CHECK(pids[0] != static_cast<long>(getpid()));

  CHECK_THROWS_MATCHES(run_hdf5_work_isolated({"a.h5", "b.h5"}, [] { std::raise(SIGBUS); }),
                       InputError,
                       Message("a.h5, b.h5: the HDF5 library failed reading one of these files "
                               "(crashed with signal 7, Bus error): it is corrupt"));
  CHECK_THROWS_MATCHES(
      run_hdf5_work_isolated({"a.h5"}, [] { throw std::runtime_error("HDF5: failed to copy"); }),
      std::runtime_error, Message("HDF5: failed to copy"));
  CHECK_THROWS_MATCHES(
      run_hdf5_work_isolated({"a.h5"}, [] { throw InputError("a.h5: not a results file"); }),
      InputError, Message("a.h5: not a results file"));
}

}  // namespace
}  // namespace eglider
