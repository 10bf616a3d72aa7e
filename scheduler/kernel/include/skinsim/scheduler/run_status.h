// How a kernel run ended. The event loop lets no failure out as an exception: a failure in
// an event callback or a continuous model becomes a kError status naming the component
// (only an interruption by a signal unwinds, as skinsim::Interrupted).
#pragma once

#include <string>

#include "skinsim/core/sim_time.h"

namespace skinsim::scheduler {

struct RunStatus {
  enum Reason { kStopTime, kStopped, kQueueEmpty, kError };
  // What was thrown, so the command line can map it to an exit code (2 input, 3 numerical).
  enum ErrorKind { kNoError, kInputError, kNumericalError, kOtherError };

  Reason reason = kStopTime;
  SimTime time;           // simulated time at which the run ended
  std::string component;  // kError: the event's owner or the continuous model; kStopped: requester
  std::string message;    // kError: what(); kStopped: the reason given to request_stop()
  ErrorKind error_kind = kNoError;

  bool ok() const { return reason != kError; }
};

// "stop_time", "stopped", "queue_empty" or "error".
inline const char* to_string(RunStatus::Reason r) {
  switch (r) {
    case RunStatus::kStopTime:
      return "stop_time";
    case RunStatus::kStopped:
      return "stopped";
    case RunStatus::kQueueEmpty:
      return "queue_empty";
    case RunStatus::kError:
      return "error";
  }
  return "?";
}

}  // namespace skinsim::scheduler
