// CostSampler's kept op costs: ops whose characters' addresses share a table slot are all
// kept and each answered with its own cost, and an address whose text changed is looked up
// again (the cache follows the text, not only the address).
#include <gtest/gtest.h>

#include <cstring>

#include "../../../scheduler/cosim/src/cosim_parts.h"

namespace hw = skinsim::hardware_models;
using skinsim::scheduler::cosim::CostSampler;

TEST(CostSampler, CollidingAddressesKeepTheirOwnCosts) {
  const hw::CostModel model(
      {{"alpha", 1e-6, 2e-6}, {"beta", 3e-6, 4e-6}, {"gamma", 5e-6, 6e-6}, {"delta", 7e-6, 8e-6}});
  CostSampler best(model, skinsim::scenario::CostMode::kBest, skinsim::Rng(1, "cost-sampler-test"));
  CostSampler worst(model, skinsim::scenario::CostMode::kWorst,
                    skinsim::Rng(1, "cost-sampler-test"));
  // Four names 128 bytes apart: the same slot of the 16-entry table for all of them.
  alignas(128) static char text[4 * 128] = {};
  const char* names[4] = {"alpha", "beta", "gamma", "delta"};
  for (int i = 0; i < 4; ++i) std::strcpy(text + 128 * i, names[i]);
  for (int round = 0; round < 5; ++round)
    for (int i = 0; i < 4; ++i) {
      const std::string_view op(text + 128 * i, std::strlen(names[i]));
      EXPECT_EQ(best(op), model.cost(names[i]).best) << names[i];
      EXPECT_EQ(worst(op), model.cost(names[i]).worst) << names[i];
    }
  // The same address, another text.
  std::strcpy(text, "delta");
  EXPECT_EQ(best(std::string_view(text, 5)), model.cost("delta").best);
  std::strcpy(text, "beta");
  EXPECT_EQ(best(std::string_view(text, 4)), model.cost("beta").best);
}
