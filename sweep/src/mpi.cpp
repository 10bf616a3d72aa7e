// The MPI session (see mpi.h): OpenMPI through its C API.
#include "skinsim/sweep/mpi.h"

#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

namespace skinsim::sweep {

bool mpi_launch_detected() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (const char* s = std::getenv(v); s && *s) return true;
  return false;
}

namespace {

// A non-negative integer from the environment variable `name`, or -1.
int env_int(const char* name) {
  const char* s = std::getenv(name);
  if (!s || !*s) return -1;
  char* end = nullptr;
  const long v = std::strtol(s, &end, 10);
  return (*end == '\0' && v >= 0 && v < (1L << 30)) ? static_cast<int>(v) : -1;
}

}  // namespace

MpiSession::MpiSession(bool enable) {
  if (!enable) return;
  active_ = true;
  // The launcher's rank and size (OpenMPI's, else PMI's): MPI_Init can wait until a
  // study's first cases are under way (start()). Unknown: initialise now.
  for (const auto& [r, n] : {std::pair{"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"},
                             std::pair{"PMI_RANK", "PMI_SIZE"}}) {
    if (env_int(r) >= 0 && env_int(n) > env_int(r)) {
      rank_ = env_int(r);
      size_ = env_int(n);
      return;
    }
  }
  start();
}

void MpiSession::start() const {
  if (!active_ || started_) return;
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    throw std::runtime_error("MPI_Init_thread failed");
  started_ = true;
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size_ > 1 && (rank != rank_ || size != size_))
    throw std::runtime_error("MPI says rank " + std::to_string(rank) + " of " +
                             std::to_string(size) + ", the environment said " +
                             std::to_string(rank_) + " of " + std::to_string(size_));
  rank_ = rank;
  size_ = size;
}

MpiSession::~MpiSession() {
  if (started_) MPI_Finalize();
}

void MpiSession::send(int to, int tag, const std::string& text) const {
  start();
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

bool MpiSession::try_receive(int from, int& source, int& tag, std::string& text) const {
  start();
  MPI_Status status;
  int flag = 0;
  MPI_Iprobe(from < 0 ? MPI_ANY_SOURCE : from, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
  if (!flag) return false;
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  text.assign(static_cast<std::size_t>(count), '\0');
  MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  source = status.MPI_SOURCE;
  tag = status.MPI_TAG;
  return true;
}

void MpiSession::receive_any(int& source, int& tag, std::string& text) const {
  // OpenMPI's blocking probe spins: rank 0's main thread would take a core from its own
  // worker threads for the whole study (2 ranks x 1 thread ran at 64 % efficiency). Poll
  // instead, sleeping 1 ms between probes: cases take 0.1 s and more.
  while (!try_receive(-1, source, tag, text))
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

void MpiSession::broadcast(std::vector<unsigned long long>& values) const {
  if (!active_) return;
  start();
  unsigned long long n = values.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  values.resize(static_cast<std::size_t>(n));
  if (n > 0)
    MPI_Bcast(values.data(), static_cast<int>(n), MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
}

int MpiSession::max_all(int value) const {
  if (!active_) return value;
  start();
  int out = value;
  MPI_Allreduce(&value, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return out;
}

}  // namespace skinsim::sweep
