// "Did you mean" for study files (private to sweep/src): the closest candidate to a
// misspelt word, by the same rule as the scenario loader (at most 3 edits and at most a
// third of the longer word).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace skinsim::sweep::detail {

// Optimal-string-alignment edit distance (insert, delete, substitute, swap neighbours).
std::size_t edit_distance(std::string_view a, std::string_view b);
// The candidate closest to `word` if it is a likely typo of it, else "".
std::string closest(std::string_view word, const std::vector<std::string>& candidates);
// `items` as "'a', 'b', 'c'".
std::string quoted_list(const std::vector<std::string>& items);

}  // namespace skinsim::sweep::detail
