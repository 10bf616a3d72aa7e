// When a command shows its progress on stderr: a line rewritten with carriage returns is
// for a terminal, not for a pipe or a log file. So only when stderr is a terminal, or when
// asked with --progress; never with -q (which wins).
#pragma once

#include <unistd.h>

namespace skinsim::apps {

inline bool show_progress(bool quiet, bool forced) {
  return !quiet && (forced || ::isatty(STDERR_FILENO) == 1);
}

}  // namespace skinsim::apps
