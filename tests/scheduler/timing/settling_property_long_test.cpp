// The settling bound against circuit runs (settling_property.h): ten more random receivers,
// twenty address steps each (slow: each case calibrates and tabulates a circuit receiver).
#include "settling_property.h"

namespace skinsim::scheduler::timing {
namespace {

TEST(SettlingPropertyLong, CircuitStepsStayWithinTheBound) {
  testing::check_random_cases(7, 10, 20);
}

}  // namespace
}  // namespace skinsim::scheduler::timing
