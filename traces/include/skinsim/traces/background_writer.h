// One thread that runs file-writing jobs in the order they were posted, so a run's
// trace files are compressed and written on the second core while the simulation goes
// on. The queue is bounded: a producer faster than the disk waits instead of holding the
// whole trace in memory.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>

namespace skinsim::traces {

class BackgroundWriter {
 public:
  explicit BackgroundWriter(std::size_t max_queued_jobs = 64);
  BackgroundWriter(const BackgroundWriter&) = delete;
  BackgroundWriter& operator=(const BackgroundWriter&) = delete;
  ~BackgroundWriter();  // runs the jobs still queued, then joins

  // Queues `job`; waits while the queue is full. A job must not throw (AtomicFile keeps
  // its own error for commit()).
  void post(std::function<void()> job);
  // Returns once every job posted before the call has run.
  void drain();

 private:
  void loop();
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> jobs_;
  std::size_t max_queued_;
  std::size_t posted_ = 0, done_ = 0;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace skinsim::traces
