// The writer thread (background_writer.h).
#include "skinsim/traces/background_writer.h"

#include <utility>

namespace skinsim::traces {

BackgroundWriter::BackgroundWriter(std::size_t max_queued_jobs)
    : max_queued_(max_queued_jobs == 0 ? 1 : max_queued_jobs), thread_([this] { loop(); }) {}

BackgroundWriter::~BackgroundWriter() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void BackgroundWriter::post(std::function<void()> job) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return jobs_.size() < max_queued_; });
  jobs_.push_back(std::move(job));
  ++posted_;
  lock.unlock();
  changed_.notify_all();
}

void BackgroundWriter::drain() {
  std::unique_lock lock(mutex_);
  const std::size_t target = posted_;
  changed_.wait(lock, [&] { return done_ >= target; });
}

void BackgroundWriter::loop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stop_ || !jobs_.empty(); });
    if (jobs_.empty()) return;  // stop_ with nothing left
    std::function<void()> job = std::move(jobs_.front());
    jobs_.pop_front();
    lock.unlock();
    changed_.notify_all();  // a producer waiting for room
    job();
    lock.lock();
    ++done_;
    changed_.notify_all();
  }
}

}  // namespace skinsim::traces
