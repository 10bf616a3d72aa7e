// Interruption by SIGINT or SIGTERM (or a stop requested by the stall watch). The handler only
// stores the signal number in a lock-free atomic; long loops (the event kernel, the study runner,
// the timing sweep) poll interrupt_signal() and unwind by throwing Interrupted, so staging folders
// are removed by their destructors and the command line exits 128 + signal (130 SIGINT, 143
// SIGTERM). A second signal while the first is being handled ends the process at once (default
// action), for a stop that does not wait.
#pragma once

#include <signal.h>

#include <atomic>
#include <stdexcept>
#include <string>

namespace skinsim {

namespace detail {
static_assert(std::atomic<int>::is_always_lock_free, "the signal flag must be lock-free");
inline std::atomic<int> pending_signal{0};

// Async-signal-safe: one atomic store, or the default action for a repeated signal.
inline void on_interrupt_signal(int sig) {
  int expected = 0;
  if (!pending_signal.compare_exchange_strong(expected, sig)) {
    ::signal(sig, SIG_DFL);
    ::raise(sig);
  }
}
}  // namespace detail

// Not a signal: the wall-clock stall watch (scheduler/stall_watch.h) stops a run that no
// longer advances simulated time through the same poll points; exit code 3.
inline constexpr int kStallStop = 0x10000;

// "SIGINT", "SIGTERM" or "the stall watch".
inline std::string signal_name(int sig) {
  return sig == SIGTERM ? "SIGTERM" : sig == kStallStop ? "the stall watch" : "SIGINT";
}

// Thrown by a poll point after a signal; carries the signal number. A command may rethrow
// it with a `detail` saying what was kept or removed (the command line prints what()).
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int sig, const std::string& detail = "")
      : std::runtime_error((sig == kStallStop ? "stopped by " : "interrupted by ") +
                           signal_name(sig) + (detail.empty() ? std::string() : ": " + detail)),
        signal_(sig) {}
  int signal_number() const { return signal_; }
  // The exit status of a process stopped by this signal: 128 + signal (130, 143); 3 (an
  // internal failure) for the stall watch.
  int exit_code() const { return signal_ == kStallStop ? 3 : 128 + signal_; }

 private:
  int signal_;
};

// Installs the handler for SIGINT and SIGTERM (the command line does, once, in main()). A
// signal the parent set to be ignored stays ignored (`nohup`, background jobs of a shell).
inline void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = &detail::on_interrupt_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  for (const int sig : {SIGINT, SIGTERM}) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    ::sigaction(sig, &sa, nullptr);
  }
}

// From any thread: makes the poll points unwind as after a signal, with `reason` (e.g.
// kStallStop) as the signal; false when a signal or another request came first.
inline bool request_stop(int reason) {
  int expected = 0;
  return detail::pending_signal.compare_exchange_strong(expected, reason);
}

// The signal received (SIGINT or SIGTERM), kStallStop, or 0; cheap enough for an inner loop.
inline int interrupt_signal() { return detail::pending_signal.load(std::memory_order_relaxed); }

// Throws Interrupted if a signal arrived.
inline void throw_if_interrupted() {
  if (const int sig = interrupt_signal()) throw Interrupted(sig);
}

namespace detail {
inline std::atomic<unsigned long long> work_steps{0};
}  // namespace detail

// A step of a long computation outside the event kernel (a circuit steady state of the
// receiver's calibration or envelope tables, about 0.1 s each): counted, so the stall watch
// takes it as progress, and a poll point (throws Interrupted after a signal).
inline void work_step() {
  detail::work_steps.fetch_add(1, std::memory_order_relaxed);
  throw_if_interrupted();
}
inline unsigned long long work_steps() {
  return detail::work_steps.load(std::memory_order_relaxed);
}

// Tests only: forget a received signal, or pretend one arrived.
inline void set_interrupt_signal_for_test(int sig) { detail::pending_signal.store(sig); }

}  // namespace skinsim
