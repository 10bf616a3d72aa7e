// "Did you mean": the rule every skinsim file loader (scenarios, studies) uses to propose
// the key or choice a misspelt word was probably meant to be.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace skinsim::scenario {

// Optimal-string-alignment edit distance (insert, delete, substitute, swap neighbours).
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `word` if it is close enough to be a likely typo (at most 3
// edits and at most a third of the longer word), else "".
std::string closest(std::string_view word, const std::vector<std::string>& candidates);

// `items` as "'a', 'b', 'c'".
std::string quoted_list(const std::vector<std::string>& items);

}  // namespace skinsim::scenario
