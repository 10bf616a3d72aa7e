// The whole-pipeline property on 200 random scenarios (random_scenarios.h); the long suite
// runs 2000 more (random_scenarios_long_test.cpp). SKINSIM_RANDOM_SCENARIOS=FIRST,COUNT
// runs other seeds instead (to replay one: FIRST,1).
#include <cstdlib>
#include <string>

#include "random_scenarios.h"

namespace skinsim::testing {
namespace {

TEST(RandomScenarios, TwoHundredEndInAVerdictOrACleanError) {
  std::uint64_t first = 1;
  int count = 200;
  if (const char* env = std::getenv("SKINSIM_RANDOM_SCENARIOS")) {
    const std::string s = env;
    first = std::stoull(s.substr(0, s.find(',')));
    count = s.find(',') == std::string::npos ? 1 : std::stoi(s.substr(s.find(',') + 1));
  }
  const PropertyTally t = check_random_scenarios(first, count);
  // The generator must reach the simulation often (99 of 200 today), or the property says
  // little; the rest are refusals at load and clean calibration errors.
  if (count == 200) {
    EXPECT_GE(t.simulated, 80);
  }
}

}  // namespace
}  // namespace skinsim::testing
