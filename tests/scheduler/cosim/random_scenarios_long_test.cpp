// The whole-pipeline property on 2000 random scenarios (label long), other seeds than the
// default suite's 200.
#include "random_scenarios.h"

namespace skinsim::testing {
namespace {

TEST(RandomScenariosLong, TwoThousandEndInAVerdictOrACleanError) {
  const PropertyTally t = check_random_scenarios(100001, 2000);
  EXPECT_GE(t.simulated, 800);
}

}  // namespace
}  // namespace skinsim::testing
