// The settling bound against circuit runs (settling_property.h): two random receivers here,
// more in settling_property_long_test.cpp.
#include "settling_property.h"

namespace skinsim::scheduler::timing {
namespace {

TEST(SettlingProperty, CircuitStepsStayWithinTheBound) {
  testing::check_random_cases(20261224, 2, 12);
}

}  // namespace
}  // namespace skinsim::scheduler::timing
