#pragma once
// Reading an HDF5 file a user gave without letting a corrupt one take eglider down. HDF5 1.10.8
// crashes (SEGV, heap overflow), loops or asks for absurd allocations on some corrupt files,
// inside its own parser (docs/fuzzing.md), which eglider cannot fix. So every reader of such a
// file first runs in a child process (fork) bounded in memory, CPU and wall-clock time: a fault
// there becomes an InputError naming the file, and only a read the child finished is repeated in
// this process. POSIX; what a user sees is in docs/errors.md.
//
// Fork copies only the calling thread: call the readers before worker threads start, and never
// while another thread is inside HDF5 (the library is not thread-safe anyway).
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace eglider {

// What the child may use: `time` of wall-clock time and of CPU time, and `memory_bytes` of
// address space beyond what this process had mapped when it forked.
struct Hdf5ProbeLimits {
  std::chrono::milliseconds time;
  std::uint64_t memory_bytes;
};

// The limits for reading a file of `file_bytes`: the base time (30 s) plus 1 s per 16 MiB, so a
// large file on a slow disk is not taken for a hang; twice memory_limit_bytes() plus 256 MiB of
// memory, room for what the readers allow themselves (they refuse grids and sample counts past
// the limit before allocating) and for HDF5's caches.
Hdf5ProbeLimits hdf5_probe_limits(std::uint64_t file_bytes);

// Sets the base time of hdf5_probe_limits. The raw-byte fuzz targets set it below libFuzzer's
// -timeout, so that a file HDF5 loops on is refused before libFuzzer counts the input as a hang.
void set_hdf5_probe_base_time(std::chrono::milliseconds base);

// Runs `read` in a child process under `limits` and returns once it finished there, or threw an
// exception other than InputError (the caller's own read then throws it again, as without the
// probe). Throws InputError with the child's message when `read` threw one (not repeating here
// a read the memory bound may have cut short), and InputError
// "PATH: the HDF5 library failed reading this file (...)" when the child crashed, ran out of time
// or memory, or stopped otherwise. Returns at once inside a probed read (nested readers), and
// after disable_hdf5_probe(). Where the system cannot fork, `read` is left to the caller alone.
void probe_hdf5_input(const std::string& path, const std::function<void()>& read,
                      const Hdf5ProbeLimits& limits);

// The read of a user's HDF5 file: probe_hdf5_input with the limits for `path`, then `read` here.
// Readers it calls, for this or other files, are not probed again: the child ran them too.
void read_hdf5_input(const std::string& path, const std::function<void()>& read);

// For work that reads HDF5 files and writes a new one (copying a results file's committed
// samples, merging shards): `work` runs in the child alone, not again here, so the output is
// written once, under the limits for all of `inputs` together. Failures as probe_hdf5_input,
// naming `inputs`; an exception other than InputError in the child is a std::runtime_error with
// its message here. Inside a probed read, after disable_hdf5_probe(), or where the system cannot
// fork, `work` runs here.
void run_hdf5_work_isolated(const std::vector<std::string>& inputs,
                            const std::function<void()>& work);

// Every later probe runs nothing and every isolated work runs here. Only for the
// structure-aware fuzz targets: their files are well formed by construction, so a fault is
// eglider's own and has to happen in the fuzzed process, where the sanitizers report it.
void disable_hdf5_probe();

}  // namespace eglider
