// Kind "faults" (private to sweep/src): random faults for a campaign's second, unseen half
// (docs/verification.md, "Random faults"): each of a seeded draw of kind, target, size and
// window from the ranges the scenario's fault keys accept (keys_faults.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "skinsim/core/sim_time.h"
#include "skinsim/scenario/fault_params.h"

namespace skinsim::sweep::detail {

struct RandomFaultsSpec {
  std::uint64_t seed = 0;
  std::size_t count = 0;
  SimTime from_max = SimTime::ms(20000);   // a window opens in [0, from_max)
  SimTime length_max = SimTime::ms(5000);  // and lasts 10 ms .. length_max (log-uniform)
};

// The hardware a fault may target.
struct FaultTargets {
  int modules = 5, pairs_per_module = 16, adc_bits = 8;
};

// `spec.count` faults, the same for the same spec and targets: kind uniform (below);
// module, pair and bits uniform over the hardware; sizes log-uniform over the keys' ranges
// (factor uniform in (0, 1)), to 3 digits; a quarter of the windows the whole run. Kinds come
// in blocks of one of each kind, in a seeded order, so every kind is drawn as often.
std::vector<scenario::FaultParams> random_faults(const RandomFaultsSpec& spec,
                                                 const FaultTargets& targets);

}  // namespace skinsim::sweep::detail
