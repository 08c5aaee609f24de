#pragma once
// The processes of one campaign run: the ranks of an MPI job (Open MPI's mpirun), or this one
// process. MPI is started only in a process that mpirun launched, so a plain `eglider run` never
// touches it, and a build without MPI has only the one process.
#include <functional>
#include <string>
#include <vector>

namespace eglider {

// The rank mpirun gave this process (from its environment), 0 when it was not launched by mpirun.
int launched_rank();

class Ranks {
 public:
  // Starts MPI on the first call in a process launched by mpirun; finalized at exit.
  static Ranks& world();

  int rank() const { return rank_; }
  int size() const { return size_; }
  // Rank and number of ranks on this node: the local rank picks the GPU.
  int local_rank() const { return local_rank_; }
  int local_size() const { return local_size_; }
  bool is_root() const { return rank_ == 0; }

  // Runs `step` on rank 0 only and gives every rank its outcome: an InputError (or any other
  // failure) on rank 0 is thrown on every rank with the same message, so all ranks exit alike.
  void on_root(const std::function<void()>& step);
  long long broadcast(long long value) const;
  // Stops every rank of the job at once (a failure on one rank would leave the others waiting).
  [[noreturn]] void abort(int exit_code) const;

 private:
  Ranks();
  ~Ranks();
  int rank_ = 0, size_ = 1, local_rank_ = 0, local_size_ = 1;
  bool started_mpi_ = false;
};

}  // namespace eglider
