// The whole-pipeline property on 200 random scenarios (random_scenarios.h); the long suite
// runs 2000 more (random_scenarios_long_test.cpp).
#include "random_scenarios.h"

namespace skinsim::testing {
namespace {

TEST(RandomScenarios, TwoHundredEndInAVerdictOrACleanError) {
  const PropertyTally t = check_random_scenarios(1, 200);
  // The generator must reach the simulation most of the time, or the property says little.
  EXPECT_GE(t.simulated, 100);
}

}  // namespace
}  // namespace skinsim::testing
