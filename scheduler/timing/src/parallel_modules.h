// Runs fn(m) for m = 0 .. count-1 on up to `threads` threads (the caller's among them),
// each thread taking the next index; results belong in the caller's slots, so they do not
// depend on the threads. An exception is rethrown after all have ended, the lowest index's.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace skinsim::scheduler::timing::detail {

template <class Fn>
void for_each_module(std::size_t count, int threads, Fn&& fn) {
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> failed(count);
  auto work = [&] {
    for (std::size_t m; (m = next.fetch_add(1)) < count;) try {
        fn(m);
      } catch (...) {
        failed[m] = std::current_exception();
      }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min<int>(threads, static_cast<int>(count)); ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  for (const auto& e : failed)
    if (e) std::rethrow_exception(e);
}

}  // namespace skinsim::scheduler::timing::detail
