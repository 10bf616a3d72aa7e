// Brute-force reference for the settling bound (timing_settling.h): random receiver
// parameters within the schema's ranges (each reference value scaled by up to 2x either way,
// IC4 of order 1 or 2), a circuit receiver driven through address steps at random times
// (random VCO and lamp phases, the receiver not yet settled from the pair before), the
// error |analog out - settled| measured on a fine grid after the window.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "skinsim/core/rng.h"
#include "skinsim/hardware_models/adc.h"
#include "skinsim/hardware_models/envelope_tables.h"
#include "skinsim/hardware_models/optics.h"
#include "skinsim/hardware_models/receiver_model.h"
#include "skinsim/scheduler/timing_settling.h"

namespace skinsim::scheduler::timing::testing {

namespace hw = skinsim::hardware_models;

struct PropertyCase {
  hw::ReceiverParams rp;
  hw::ModuleParams module;
  hw::OpticsParams optics;
  std::string text;
};

// Log-uniform in [ref / 2, ref x 2].
inline double around(Rng& rng, double ref) { return ref * std::pow(2.0, rng.uniform(-1.0, 1.0)); }

inline PropertyCase random_case(Rng& rng) {
  PropertyCase c;
  hw::ReceiverParams& p = c.rp;
  p.beta_f = around(rng, p.beta_f);
  p.cje_f = around(rng, p.cje_f);
  p.cjc_f = around(rng, p.cjc_f);
  p.load_ohm = around(rng, p.load_ohm);
  p.highpass_hz = around(rng, p.highpass_hz);
  p.limiter_v = around(rng, p.limiter_v);
  p.kv_per_v = around(rng, p.kv_per_v);
  p.gm_a_v = around(rng, p.gm_a_v);
  p.r2_ohm = around(rng, p.r2_ohm);
  p.c2_f = around(rng, p.c2_f);
  p.r3_ohm = around(rng, p.r3_ohm);
  p.c3_f = around(rng, p.c3_f);
  p.out_corner_hz = around(rng, p.out_corner_hz);
  p.out_order = rng.uniform() < 0.25 ? 1 : 2;
  c.module.f0_hz = rng.uniform(9000.0, 11400.0);
  c.module.phase0 = rng.uniform();
  c.optics.ambient_dc_a = around(rng, c.optics.ambient_dc_a);
  c.optics.ambient_ripple_a = c.optics.ambient_dc_a * rng.uniform(0.0, 0.04);
  p.calibration_ambient_a = c.optics.ambient_dc_a;
  char b[512];
  std::snprintf(b, sizeof b,
                "beta %.0f cje %.3g cjc %.3g RL %.0f hp %.0f VL %.3f kv %.3f gm %.3g R2 %.0f "
                "C2 %.3g R3 %.0f C3 %.3g IC4 %.0f Hz order %d f0 %.0f ambient %.3g ripple %.3g",
                p.beta_f, p.cje_f, p.cjc_f, p.load_ohm, p.highpass_hz, p.limiter_v, p.kv_per_v,
                p.gm_a_v, p.r2_ohm, p.c2_f, p.r3_ohm, p.c3_f, p.out_corner_hz, p.out_order,
                c.module.f0_hz, c.optics.ambient_dc_a, c.optics.ambient_ripple_a);
  c.text = b;
  return c;
}

// One window after the address step: the bound for samples from it on and the worst error
// seen there.
struct WindowResult {
  double window_s = 0, bound = 0, transient = 0, observed = 0;
  std::string worst_text;
};

struct CaseResult {
  ReceiverSettling settling;  // at the first window
  std::vector<WindowResult> windows;
};

// Two windows: the reference poll's 1.252 ms and the chain's time to settle within a quarter
// count (there the steady term dominates the bound). `steps` random address steps, each
// sampled every 5 us from the window to 1 ms after it.
inline CaseResult check_case(const PropertyCase& c, int steps, Rng& rng) {
  const hw::ReceiverCalibration cal = hw::calibrate_receiver(c.rp, c.module);
  const hw::ReceiverModel model =
      hw::compile_receiver(cal.params, c.module, hw::Fidelity::kCircuit);
  const double lsb = hw::Adc(hw::AdcParams{}).lsb_v();
  const double lock = cal.lock_threshold_a;
  const double top = std::max(64.0 * lock, model.tables->pulse_grid_a.back());
  CaseResult r;
  r.settling = receiver_settling(model, c.optics, lsb, lock, top, 1.252e-3);
  const double w_long =
      std::max(1.252e-3, chain_settle_time_s(r.settling.chain, 0.25 / r.settling.swing_counts));
  for (double w : {1.252e-3, w_long}) {
    WindowResult x;
    x.window_s = w;
    x.transient = chain_residual_after(r.settling.chain, w) * r.settling.swing_counts;
    x.bound = x.transient + r.settling.steady.bound;
    r.windows.push_back(x);
  }
  auto pick = [&] {
    return rng.uniform() < 0.15 ? 0.0 : lock / 8 * std::pow(top / (lock / 8), rng.uniform());
  };
  for (int s = 0; s < steps; ++s) {
    const double a0 = pick(), a = pick(), b = pick();
    const double t1 = rng.uniform(0.3e-3, 2.5e-3), t2 = t1 + rng.uniform(0.3e-3, 1.5e-3);
    auto rx = hw::make_receiver(model, hw::receiver_input(c.optics, a0));
    rx->advance_to(t1);
    rx->set_input(hw::receiver_input(c.optics, a));
    rx->advance_to(t2);
    rx->set_input(hw::receiver_input(c.optics, b));
    const double settled = rx->settled_analog_out_v();
    const double offset = rng.uniform(0.0, 5e-6);
    for (double u = 1.252e-3 + offset; u <= w_long + 1e-3; u += 5e-6) {
      rx->advance_to(t2 + u);
      const double e = std::abs(rx->analog_out_v() - settled) / lsb;
      for (auto& x : r.windows)
        if (u >= x.window_s && u <= x.window_s + 1e-3 && e > x.observed) {
          x.observed = e;
          char b2[200];
          std::snprintf(b2, sizeof b2,
                        "step %.2f -> %.2f -> %.2f x lock at %.3f ms, sample %.1f us after",
                        a0 / lock, a / lock, b / lock, t2 * 1e3, u * 1e6);
          x.worst_text = b2;
        }
    }
  }
  return r;
}

// Runs `cases` random cases from `seed` and checks every window of each.
inline void check_random_cases(std::uint64_t seed, int cases, int steps) {
  Rng rng(seed, "settling-property");
  for (int i = 0; i < cases; ++i) {
    const PropertyCase c = random_case(rng);
    const CaseResult r = check_case(c, steps, rng);
    std::printf("case %d: %s\n  steady %.3f (worst %.3f at %.1f x lock)\n", i, c.text.c_str(),
                r.settling.steady.bound, r.settling.steady.worst,
                r.settling.steady.worst_pulse_a / r.settling.steady.pulse_a[1] / 8);
    for (const auto& x : r.windows) {
      std::printf("  window %.3f ms: bound %.3f (transient %.3f), observed %.3f (%s)\n",
                  x.window_s * 1e3, x.bound, x.transient, x.observed, x.worst_text.c_str());
      EXPECT_LE(x.observed, x.bound)
          << c.text << "\nwindow " << x.window_s << " s: " << x.worst_text;
      EXPECT_GT(x.observed, 0.0);
    }
  }
}

}  // namespace skinsim::scheduler::timing::testing
