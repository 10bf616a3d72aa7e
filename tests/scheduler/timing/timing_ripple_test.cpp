// The ripple bound (timing_ripple.h) against an independent simulator: ngspice on the
// written deck of the same module under the same light gives the same swing of analog out
// over a lamp-ripple period; and the bound orders the designs as the swing does (a lower
// high-pass corner or a brighter flicker fails the 2 counts, no ripple passes them).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../../hardware_models/spice_run.h"
#include "skinsim/hardware_models/adc.h"
#include "skinsim/hardware_models/hardware_model.h"
#include "skinsim/hardware_models/optics.h"
#include "skinsim/hardware_models/spice_deck.h"
#include "skinsim/scenario/load.h"
#include "skinsim/scheduler/timing_ripple.h"

namespace skinsim::scheduler::timing {
namespace {

namespace hw = skinsim::hardware_models;

scenario::Scenario rectangle(const std::vector<std::string>& sets) {
  return scenario::load_scenario_or_throw(
      std::string(SKINSIM_SOURCE_DIR) + "/scenarios/paper/rectangle.yaml", sets);
}

// ngspice's peak-to-peak of analog out (counts) over the ripple period after `settle_s`.
double spice_peak_to_peak(const scenario::Scenario& sc, int module, double pulse_a, double settle_s,
                          const std::string& name) {
  const hw::HardwareModel hwm =
      hw::compile_hardware(sc.hardware, sc.arm.geometry, sc.sim.fidelity, sc.sim.seed);
  const hw::ReceiverModel& m = hwm.receivers.at(static_cast<std::size_t>(module));
  hw::SpiceBench bench;
  bench.input = hw::receiver_input(sc.hardware.optics, pulse_a);
  const double window = 1.0 / sc.hardware.optics.ambient_ripple_hz;
  bench.duration_s = settle_s + window;
  bench.max_step_s = 0.5e-6;
  spice_test::Wave w;
  const auto dir = spice_test::scratch_dir(name);
  EXPECT_EQ(spice_test::run_ngspice(m.params, m.module, bench, dir, w), 0) << dir;
  double lo = 1e300, hi = -1e300;
  for (double t = settle_s; t <= bench.duration_s; t += 1e-6)
    lo = std::min(lo, w.at(t)), hi = std::max(hi, w.at(t));
  return (hi - lo) / hw::Adc(sc.hardware.adc).lsb_v();
}

TEST(RippleBound, SwingAgreesWithNgspice) {
  if (!spice_test::ngspice_on_path()) GTEST_SKIP() << "ngspice not installed";
  for (const char* hp : {"6400", "640"}) {
    const scenario::Scenario sc = rectangle({std::string("hardware.receiver.highpass_hz=") + hp});
    const RippleBound b = ripple_bound(sc, 2);
    ASSERT_FALSE(b.levels.empty());
    // The largest swing of the worst module's levels, and the level nearest the middle.
    std::size_t k = 0;
    for (std::size_t i = 1; i < b.levels.size(); ++i)
      if (b.levels[i].peak_to_peak_counts > b.levels[k].peak_to_peak_counts) k = i;
    for (std::size_t i : {k, b.levels.size() / 2}) {
      const RippleLevel& l = b.levels[i];
      const double spice =
          spice_peak_to_peak(sc, b.worst_module, l.pulse_a, 2e-3, std::string("ripple") + hp);
      // 10 mV (0.5 counts) per extreme between the two simulators, and ngspice's own step.
      EXPECT_NEAR(l.peak_to_peak_counts, spice, 1.0 + 0.05 * spice)
          << "high-pass " << hp << " Hz, " << l.pulse_a * 1e9 << " nA";
    }
  }
}

TEST(RippleBound, OrdersTheDesignsAsTheSwingDoes) {
  const double none = ripple_bound(rectangle({"hardware.optics.ambient_ripple_a=0"})).bound_counts;
  const double base = ripple_bound(rectangle({})).bound_counts;
  const double bright =
      ripple_bound(rectangle({"hardware.optics.ambient_ripple_a=2e-7"})).bound_counts;
  const double low_corner =
      ripple_bound(rectangle({"hardware.receiver.highpass_hz=640"})).bound_counts;
  EXPECT_LT(none, base);
  EXPECT_LT(base, 2.0);  // the reference design meets its 2 counts
  EXPECT_GT(bright, 2.0);
  EXPECT_GT(low_corner, bright);
}

}  // namespace
}  // namespace skinsim::scheduler::timing
