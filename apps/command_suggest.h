// An unknown subcommand named, with the closest known one (`skinsim rnu` -> did you mean
// `run`?), before CLI11 would call it an unexpected argument.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace skinsim::apps {

// Edit distance: insert, delete, substitute, swap two neighbours (1 each).
std::size_t edit_distance(const std::string& a, const std::string& b);
// The known name closest to `word` if it is close enough to be a likely typo (distance at
// most 2 and under half of the word, or `word` a prefix of exactly one name), else "".
std::string closest_name(const std::string& word, const std::vector<std::string>& names);
// Walks the leading words of argv down the subcommand tree of `app`; the message for the
// first word that names no subcommand where one is required, or nothing.
std::optional<std::string> unknown_subcommand(const CLI::App& app, int argc,
                                              const char* const* argv);

}  // namespace skinsim::apps
