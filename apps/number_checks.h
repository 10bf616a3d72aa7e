// One check for every numeric command-line option: a real must be a finite number (no nan,
// inf), an integer a plain decimal within its type's range (no silent clamping by strtoll,
// no octal or hex reading of "010" or "0x10", no negative unsigned wrapping to 2^64 - 1).
#pragma once

#include <CLI/CLI.hpp>

namespace skinsim::apps {

// Adds the check to every FLOAT, INT and UINT option of `app` and its subcommands.
void add_number_checks(CLI::App& app);

// Option checks with plain messages ("must be > 0, got '-1'"), instead of CLI11's
// PositiveNumber / NonNegativeNumber ranges that print 1.8e308 in full.
CLI::Validator positive_number();
CLI::Validator non_negative_number();

}  // namespace skinsim::apps
