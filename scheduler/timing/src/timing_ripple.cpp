// The ripple bound of analog out on the circuit model (timing_ripple.h, docs/timing.md).
#include "skinsim/scheduler/timing_ripple.h"

#include "parallel_modules.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "skinsim/core/interrupt.h"
#include "skinsim/hardware_models/adc.h"
#include "skinsim/hardware_models/hardware_model.h"
#include "skinsim/hardware_models/optics.h"
#include "skinsim/scenario/scenario.h"
#include "skinsim/scheduler/timing_sensing.h"
#include "skinsim/scheduler/timing_settling.h"

namespace skinsim::scheduler::timing {
namespace {

namespace hw = skinsim::hardware_models;

struct ModuleRipple {
  std::vector<RippleLevel> levels;
  double worst = 0, grid_margin = 0, sampling_margin = 0, bound = 0;
  double settle_s = 0, window_s = 0, step_s = 0;
};

// One module's circuit receiver at each level (see the header).
ModuleRipple module_ripple(const hw::ReceiverModel& envelope_model, const hw::OpticsParams& optics,
                           double lsb_v, const std::vector<double>& levels_a) {
  hw::ReceiverModel model = envelope_model;  // same calibrated parameters, circuit fidelity
  model.fidelity = hw::Fidelity::kCircuit;
  model.tables.reset();
  const hw::ReceiverParams& rp = model.params;
  ModuleRipple r;
  const double weakest =
      rp.dark_current_a + std::max(0.0, optics.ambient_dc_a - std::abs(optics.ambient_ripple_a));
  const SettlingChain chain = settling_chain(rp, hw::Fidelity::kCircuit, weakest);
  const double swing = std::max(1.0, rp.out_max_v - rp.out_min_v) / lsb_v;
  r.settle_s = std::max(2e-3, chain_settle_time_s(chain, 0.01 / swing));
  const double f_max = model.module.f0_hz * (1.0 + rp.vco_clamp);
  r.step_s = std::min(5e-6, 1.0 / (20.0 * f_max));
  const bool ripple = optics.ambient_ripple_a != 0.0 && optics.ambient_ripple_hz > 0.0;
  r.window_s = ripple ? 1.0 / optics.ambient_ripple_hz : 20.0 / model.module.f0_hz;
  hw::OpticsParams dc = optics;
  dc.ambient_ripple_a = 0;
  const auto steps = static_cast<long>(std::ceil(r.window_s / r.step_s));
  for (double p : levels_a) {
    throw_if_interrupted();
    const double settled = hw::settled_analog_out_v(model, hw::receiver_input(dc, p));
    auto rx = hw::make_receiver(model, hw::receiver_input(optics, p));
    double lo = 1e300, hi = -1e300, sum = 0;
    for (long i = 0; i <= steps; ++i) {
      rx->advance_to(r.settle_s + static_cast<double>(i) * r.step_s);
      const double e = (rx->analog_out_v() - settled) / lsb_v;
      lo = std::min(lo, e), hi = std::max(hi, e), sum += e;
    }
    RippleLevel l;
    l.pulse_a = p;
    l.deviation_counts = std::max(std::abs(lo), std::abs(hi));
    l.peak_to_peak_counts = hi - lo;
    l.mean_shift_counts = sum / static_cast<double>(steps + 1);
    r.worst = std::max(r.worst, l.deviation_counts);
    // A sampled extreme misses the true one by at most (1 - cos(pi f dt)) of the swing.
    r.sampling_margin =
        std::max(r.sampling_margin,
                 (1.0 - std::cos(std::numbers::pi * f_max * r.step_s)) * l.peak_to_peak_counts);
    r.levels.push_back(l);
  }
  for (std::size_t k = 0; k + 1 < r.levels.size(); ++k)
    r.grid_margin =
        std::max(r.grid_margin,
                 std::abs(r.levels[k + 1].deviation_counts - r.levels[k].deviation_counts) / 2);
  r.bound = r.worst + r.grid_margin + r.sampling_margin;
  return r;
}

}  // namespace

RippleBound ripple_bound(const scenario::Scenario& sc, int threads) {
  const hw::HardwareModel hwm =
      hw::compile_hardware(sc.hardware, sc.arm.geometry, sc.sim.fidelity, sc.sim.seed);
  const double lsb = hw::Adc(sc.hardware.adc).lsb_v();
  const SensingDistances sd = sensing_distances(sc, hwm.calibration);
  const auto& op = sc.hardware.optics;
  // From the detection threshold (or the lock threshold, when the threshold lies beyond the
  // range table) to 2 x the reference, 2^(1/3) apart.
  double lo = sd.threshold_photocurrent_a;
  if (!(lo > 0) || !std::isfinite(lo)) lo = hwm.calibration.lock_threshold_a;
  double hi = 2.0 * sd.reference_photocurrent_a;
  if (!(hi > lo) || !std::isfinite(hi)) hi = 64.0 * hwm.calibration.lock_threshold_a;
  std::vector<double> levels;
  for (int k = 0;; ++k) {
    const double p = lo * std::pow(2.0, k / 3.0);
    levels.push_back(std::min(p, hi));
    if (p >= hi) break;
  }
  std::vector<ModuleRipple> per(hwm.receivers.size());
  detail::for_each_module(per.size(), threads, [&](std::size_t m) {
    per[m] = module_ripple(hwm.receivers[m], op, lsb, levels);
  });

  RippleBound b;
  std::string per_module;
  for (std::size_t m = 0; m < per.size(); ++m) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s%zu: %.3f", m ? ", " : "", m, per[m].bound);
    per_module += buf;
    if (m == 0 || per[m].bound > per[static_cast<std::size_t>(b.worst_module)].bound)
      b.worst_module = static_cast<int>(m);
  }
  const ModuleRipple& w = per[static_cast<std::size_t>(b.worst_module)];
  b.levels = w.levels;
  b.worst_counts = w.worst;
  b.grid_margin = w.grid_margin;
  b.sampling_margin = w.sampling_margin;
  b.bound_counts = w.bound;
  std::string rows;
  for (const RippleLevel& l : w.levels) {
    char buf[128];
    std::snprintf(buf, sizeof buf,
                  "\n  %.4g nA: deviation %.3f, peak-to-peak %.3f, mean shift %+.3f",
                  l.pulse_a * 1e9, l.deviation_counts, l.peak_to_peak_counts, l.mean_shift_counts);
    rows += buf;
  }
  char buf[1024];
  std::snprintf(
      buf, sizeof buf,
      "circuit model of each module at the scenario's ambient %.4g uA DC + %.4g uA ripple at "
      "%.4g Hz (high-pass corner %.4g Hz)\n"
      "levels: pulse photocurrents from the detection threshold's %.4g nA to 2 x the "
      "reference's %.4g nA, 2^(1/3) apart (%zu)\n"
      "each: settle %.2f ms from a quiescent start, then every %.2f us over %.3f ms; deviation = "
      "max |analog out - the ripple-free settled value| (LSB %.2f mV)\n"
      "per module (bound = worst + grid margin + sampling margin): %s\n"
      "module %d: %.3f + %.3f + %.3f = %.3f counts; by level (counts):",
      op.ambient_dc_a * 1e6, op.ambient_ripple_a * 1e6, op.ambient_ripple_hz,
      sc.hardware.receiver.highpass_hz, lo * 1e9, sd.reference_photocurrent_a * 1e9, levels.size(),
      w.settle_s * 1e3, w.step_s * 1e6, w.window_s * 1e3, lsb * 1e3, per_module.c_str(),
      b.worst_module, w.worst, w.grid_margin, w.sampling_margin, w.bound);
  b.derivation = buf + rows;
  return b;
}

}  // namespace skinsim::scheduler::timing
