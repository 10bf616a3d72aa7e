// Invariants of a model's parameters or state. The scenario schema (scenario/src/keys_*.cpp)
// is the one place that checks user input against its range; a model asserts what it needs
// of what it is handed, and a failure there is a bug of the caller, not bad input.
#pragma once

#include <stdexcept>
#include <string>

namespace skinsim {

// A broken invariant: the command line reports an internal error (exit 3), the event
// kernel a run error of kind "other", never a bad-input message.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

namespace detail {
[[noreturn]] inline void invariant_failed(const char* condition, const char* file, int line,
                                          const std::string& what) {
  throw InternalError(std::string("invariant broken at ") + file + ":" + std::to_string(line) +
                      ": " + what + " (" + condition + ")");
}
}  // namespace detail

}  // namespace skinsim

// Asserts an invariant (always on: a cheap check at construction, never in an inner loop).
// `what` says what should hold, naming the parameter.
#define SKINSIM_INVARIANT(condition, what) \
  ((condition) ? static_cast<void>(0)      \
               : ::skinsim::detail::invariant_failed(#condition, __FILE__, __LINE__, (what)))
