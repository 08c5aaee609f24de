#include "host/campaign/ranks.h"

#include <cstdlib>
#include <stdexcept>

#include "host/base/errors.h"
#ifdef EGLIDER_HAVE_MPI
#include <mpi.h>
#endif

namespace eglider {
namespace {

int environment_number(const char* name, int otherwise) {
  const char* text = std::getenv(name);
  return text && *text ? std::atoi(text) : otherwise;
}

bool launched_by_mpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr;
}

}  // namespace

int launched_rank() {
  return environment_number("OMPI_COMM_WORLD_RANK", environment_number("PMIX_RANK", 0));
}

Ranks& Ranks::world() {
  static Ranks ranks;
  return ranks;
}

Ranks::Ranks() {
#ifdef EGLIDER_HAVE_MPI
  if (!launched_by_mpirun())
    return;
  int provided = 0;
  // Rank 0 computes on a second thread while its main thread talks to the other ranks; only
  // the main thread calls MPI.
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  started_mpi_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node);
  MPI_Comm_rank(node, &local_rank_);
  MPI_Comm_size(node, &local_size_);
  MPI_Comm_free(&node);
#endif
}

Ranks::~Ranks() {
#ifdef EGLIDER_HAVE_MPI
  if (started_mpi_)
    MPI_Finalize();
#endif
}

void Ranks::on_root(const std::function<void()>& step) {
  if (size_ == 1) {
    step();
    return;
  }
  // Status 0 ok, 2 InputError, 1 any other failure; then the message.
  long long status = 0;
  std::string message;
  if (is_root()) {
    try {
      step();
    } catch (const InputError& e) {
      status = 2;
      message = e.what();
    } catch (const std::exception& e) {
      status = 1;
      message = e.what();
    }
  }
#ifdef EGLIDER_HAVE_MPI
  MPI_Bcast(&status, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  if (status == 0)
    return;
  long long length = static_cast<long long>(message.size());
  MPI_Bcast(&length, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  message.resize(static_cast<size_t>(length));
  MPI_Bcast(message.data(), static_cast<int>(length), MPI_CHAR, 0, MPI_COMM_WORLD);
#endif
  if (status == 2)
    throw InputError(message);
  throw std::runtime_error(message);
}

long long Ranks::broadcast(long long value) const {
#ifdef EGLIDER_HAVE_MPI
  if (size_ > 1)
    MPI_Bcast(&value, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
#endif
  return value;
}

void Ranks::abort(int exit_code) const {
#ifdef EGLIDER_HAVE_MPI
  if (started_mpi_)
    MPI_Abort(MPI_COMM_WORLD, exit_code);
#endif
  std::exit(exit_code);
}

}  // namespace eglider
