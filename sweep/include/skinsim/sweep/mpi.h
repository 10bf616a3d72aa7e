// MPI for `skinsim study` (docs/studies.md). MPI is initialised only when the process was
// started by mpirun (OpenMPI sets OMPI_COMM_WORLD_SIZE; PMI_SIZE / PMIX_RANK are accepted
// too), so plain runs never touch MPI. Only the thread that created the session calls MPI.
#pragma once

#include <string>
#include <vector>

namespace skinsim::sweep {

// True if the environment says this process is one rank of an MPI launch.
bool mpi_launch_detected();

class MpiSession {
 public:
  // A session of the launch when `enable` (otherwise a one-process session): the rank and
  // size come from the launcher's environment, and MPI itself (MPI_THREAD_FUNNELED) is
  // initialised by start() or the first call that talks to another rank, on this thread.
  // MPI_Init takes about 0.35 s of wall time: a study starts its first cases before it.
  explicit MpiSession(bool enable);
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  ~MpiSession();  // MPI_Finalize (when started)

  // Initialises MPI unless done (throws if it disagrees with the environment's rank).
  void start() const;

  bool active() const { return active_; }
  int rank() const { return rank_; }
  int size() const { return size_; }

  // Point-to-point text messages (rank 0 gathers); tag distinguishes kinds of message.
  void send(int to, int tag, const std::string& text) const;
  // Receives the next message from any rank: (source, tag, text); polls, sleeping 1 ms
  // between probes.
  void receive_any(int& source, int& tag, std::string& text) const;
  // The next message from rank `from` (-1: any rank) if one has arrived; false at once if not.
  bool try_receive(int from, int& source, int& tag, std::string& text) const;
  // Rank 0's `values` to every rank (the others' are replaced).
  void broadcast(std::vector<unsigned long long>& values) const;
  // All ranks agree: the maximum of `value` over the ranks.
  int max_all(int value) const;

 private:
  bool active_ = false;
  mutable bool started_ = false;
  mutable int rank_ = 0, size_ = 1;
};

}  // namespace skinsim::sweep
