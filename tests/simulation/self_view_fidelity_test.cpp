// Module 4's tail pairs looking along the upper arm (theta2 near 50 deg: docs/timing.md,
// "The scope") get far more than 64x their lock threshold from the arm itself. At envelope
// fidelity they read what the circuit fidelity reads of the same short run, within a few
// counts (the envelope tables' pulse grid reaches the module's light ceiling; before it
// ended at 64x lock and these pairs read 15-30 counts off the circuit).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "skinsim/scheduler/cosim.h"
#include "skinsim/simulation/simulation.h"

namespace skinsim {
namespace {

const std::string kRectangle = std::string(SKINSIM_SOURCE_DIR) + "/scenarios/paper/rectangle.yaml";

// Module 4's last codes every 11 ms of a short run whose elbow sweeps through the self-viewing
// pose (theta2 46 -> 54 deg), the box far away (the light is the arm's own), at `fidelity`.
std::vector<std::vector<int>> module4_codes(const std::string& fidelity) {
  Simulation sim(
      kRectangle,
      {"sim.max_time=1", "sim.fidelity=" + fidelity, "world.obstacles[0].x_m=5",
       "host.start_theta1_deg=43.76", "host.start_theta2_deg=46",
       "host.targets=[{theta1_deg: 43.76, theta2_deg: 54}]", "expect.leg_results=[reached]"});
  std::vector<std::vector<int>> codes;
  for (int k = 1; !sim.over() && k < 200; ++k) {
    sim.advance_to(SimTime::ms(11 * k));
    const scheduler::CosimProbe p = sim.probe();
    const std::size_t per = p.pairs.size() / p.modules.size();
    std::vector<int> c;
    for (std::size_t j = 4 * per; j < 5 * per; ++j) c.push_back(p.pairs[j].code);
    codes.push_back(c);
  }
  return codes;
}

TEST(SelfViewFidelity, TailPairsReadTheCircuitsCodesAtEnvelopeFidelity) {
  const auto env = module4_codes("envelope"), circ = module4_codes("circuit");
  ASSERT_EQ(env.size(), circ.size());
  int worst = 0, bright = 0;
  for (std::size_t k = 0; k < env.size(); ++k)
    for (std::size_t j = 0; j < env[k].size(); ++j) {
      if (circ[k][j] < 0) continue;
      worst = std::max(worst, std::abs(env[k][j] - circ[k][j]));
      if (circ[k][j] < 100) ++bright;  // far more light than the 3 V level (code 154)
    }
  std::printf("module 4: %zu probes, %d bright codes, worst |envelope - circuit| %d counts\n",
              env.size(), bright, worst);
  EXPECT_GT(bright, 0);  // the pose does light the tail pairs
  EXPECT_LE(worst, 3);
}

}  // namespace
}  // namespace skinsim
