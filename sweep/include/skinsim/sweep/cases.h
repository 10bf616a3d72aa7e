// The cases of a study. Grid parameters (values, range) combine as a cartesian product in
// file order, the first parameter varying slowest; with random parameters every grid point
// is repeated `samples` times, the random values drawn from one seeded stream
// Rng(study seed, "sweep.random") in case order, parameter order. Each case has a seed
// derived from (study seed, index) only, and an id hashing (study hash, index, sets).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "skinsim/sweep/study.h"

namespace skinsim::sweep {

struct Case {
  std::size_t index = 0;
  std::uint64_t seed = 0;
  std::vector<std::pair<std::string, std::string>> sets;  // key -> value, parameter order
  std::optional<std::size_t> world;  // kind "worlds": the world's index in the set
  std::string id;                    // case_id(study hash, index, sets, world)
};

// Every case of the study, in index order. Kind "worlds": the worlds vary slowest (case
// index = world k x grid size + grid point), each world index first + k.
std::vector<Case> enumerate_cases(const Study& study);
// The number of cases (grid size × samples) without building them.
std::size_t case_count(const Study& study);

// The seed of case `index`: a function of (study seed, index) only.
std::uint64_t case_seed(std::uint64_t study_seed, std::size_t index);
// SHA-256 of what determines the cases and their results: kind, fidelity, seed, samples,
// the base scenario's hash and every parameter's key and values, and the worlds section
// of kind "worlds" (not the name, not plots).
std::string study_hash(const Study& study);
// SHA-256 of (study hash, index, sets[, world]): identifies a finished case for resuming.
std::string case_id(const std::string& study_hash, std::size_t index,
                    const std::vector<std::pair<std::string, std::string>>& sets,
                    std::optional<std::size_t> world = std::nullopt);

// "key=value" for each set, in order (what scenario::load_scenario takes).
std::vector<std::string> set_strings(const std::vector<std::pair<std::string, std::string>>& sets);

}  // namespace skinsim::sweep
