// One check for every numeric command-line option: a real must be a finite number (no nan,
// inf), an integer a plain decimal within its type's range (no silent clamping by strtoll,
// no octal or hex reading of "010" or "0x10", no negative unsigned wrapping to 2^64 - 1).
#pragma once

#include <CLI/CLI.hpp>

namespace skinsim::apps {

// Adds the check to every FLOAT, INT and UINT option of `app` and its subcommands.
void add_number_checks(CLI::App& app);

}  // namespace skinsim::apps
