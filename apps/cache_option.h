// `--no-cache` for the commands that build receiver envelope tables (run, timing, study,
// response, receiver): the tables and the receiver calibration are then built afresh from
// circuit runs, and their cache (hardware_models/table_cache.h, calibration_cache.h) is
// neither read nor written.
#pragma once

#include <CLI/CLI.hpp>

#include "skinsim/hardware_models/table_cache.h"

namespace skinsim::apps {

// Adds --no-cache to `sub`; the flag lands in `no_cache`.
inline void add_no_cache_option(CLI::App& sub, bool& no_cache) {
  sub.add_flag("--no-cache", no_cache,
               "Build the receiver envelope tables and calibration afresh, without reading or "
               "writing the cache ($SKINSIM_CACHE_DIR, else $XDG_CACHE_HOME/skinsim or "
               "~/.cache/skinsim)");
}

// Holds the table cache's switch for one command's callback.
using NoCacheScope = hardware_models::envelope::TableCacheScope;

}  // namespace skinsim::apps
