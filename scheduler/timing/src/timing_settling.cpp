// The settling bound at the fidelity in force (timing_settling.h, docs/timing.md).
#include "skinsim/scheduler/timing_settling.h"

#include "parallel_modules.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>

#include "skinsim/checks/consistency.h"
#include "skinsim/hardware_models/adc.h"
#include "skinsim/hardware_models/envelope_tables.h"
#include "skinsim/hardware_models/hardware_model.h"
#include "skinsim/hardware_models/optics.h"
#include "skinsim/hardware_models/optics_bound.h"
#include "skinsim/hardware_models/receiver_blocks.h"
#include "skinsim/hardware_models/skin_layout.h"
#include "skinsim/scenario/scenario.h"
#include "skinsim/scheduler/timing_model.h"

namespace skinsim::scheduler::timing {
namespace {

namespace hw = skinsim::hardware_models;
constexpr double kStep = 1e-7;  // grid of the chain's unit step (s)

double largest_tau_s(const SettlingChain& c) {
  const double w = 2 * std::numbers::pi * c.corner_hz;
  double t = c.order == 1 ? 1.0 / w : std::numbers::sqrt2 / w;
  for (double x : c.taus_s) t = std::max(t, x);
  return t;
}

// Grid of the unit step: 0.1 us, coarser only for a horizon beyond 2e6 steps.
double grid_step_s(double t_end_s) { return std::max(kStep, t_end_s / 2e6); }

// |1 - s(t)| of the chain's unit step on the grid t = i h, i = 0..n, by the exact
// discretisation x_{k+1} = e^{Ah} x_k + (e^{Ah} - I) A^-1 b (stiff poles need no small step).
std::vector<double> chain_residuals(const SettlingChain& c, double t_end_s, double h) {
  const double w = 2 * std::numbers::pi * c.corner_hz;
  const auto np = static_cast<Eigen::Index>(c.taus_s.size()), nx = np + 2;
  // x = [p_1..p_n, y, y', 1]: p_i' = (p_{i-1} - p_i)/tau_i (p_0 = 1); IC4 driven by p_n.
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(nx + 1, nx + 1);
  for (Eigen::Index i = 0; i < np; ++i) {
    const double k = 1.0 / c.taus_s[static_cast<std::size_t>(i)];
    m(i, i) = -k;
    m(i, i == 0 ? nx : i - 1) = k;  // from the unit input or the pole before
  }
  const Eigen::Index in = np == 0 ? nx : np - 1, y = np, yd = np + 1;
  if (c.order == 1) {
    m(y, in) += w;
    m(y, y) = -w;
  } else {
    m(y, yd) = 1;
    m(yd, in) += w * w;
    m(yd, y) = -w * w;
    m(yd, yd) = -std::numbers::sqrt2 * w;
  }
  const Eigen::MatrixXd phi = (m * h).exp();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(nx + 1);
  x(nx) = 1.0;
  const auto n = static_cast<std::size_t>(std::ceil(t_end_s / h));
  std::vector<double> r(n + 1);
  r[0] = 1.0;
  for (std::size_t i = 1; i <= n; ++i) {
    x = phi * x;
    r[i] = std::abs(1.0 - x(y));
  }
  return r;
}

// Largest settled step of analog out before the clamp, in volts: the quadrature detector's
// settled rise is at most R3 gm V_L in magnitude (|v_in| <= V_L), times IC4's gain, both ways.
double swing_v(const hw::ReceiverParams& rp) {
  const double rise = rp.r3_ohm * rp.gm_a_v * rp.limiter_v;
  return std::max(rp.out_max_v - rp.out_min_v, 2.0 * std::abs(rp.out_gain) * rise);
}

std::string us(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f us", s * 1e6);
  return b;
}

}  // namespace

double phototransistor_slow_tau_s(const hw::ReceiverParams& rp, double i_ph_a) {
  const hw::blocks::PhototransistorDc dc = hw::blocks::phototransistor_dc(rp, i_ph_a);
  // Central differences of the node equations (their Jacobian is smooth in vb, ve).
  const double h = 1e-6;
  double j[2][2];
  for (int c = 0; c < 2; ++c) {
    double up[2], dn[2];
    const double db = c == 0 ? h : 0.0, de = c == 1 ? h : 0.0;
    hw::blocks::phototransistor_rates(rp, dc.vb + db, dc.ve + de, i_ph_a, up[0], up[1]);
    hw::blocks::phototransistor_rates(rp, dc.vb - db, dc.ve - de, i_ph_a, dn[0], dn[1]);
    for (int r = 0; r < 2; ++r) j[r][c] = (up[r] - dn[r]) / (2 * h);
  }
  const double tr = j[0][0] + j[1][1], det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
  const std::complex<double> disc = std::sqrt(std::complex<double>(tr * tr - 4 * det));
  const double re1 = std::abs(((tr + disc) / 2.0).real()),
               re2 = std::abs(((tr - disc) / 2.0).real());
  return 1.0 / std::min(re1, re2);
}

SettlingChain settling_chain(const hw::ReceiverParams& rp, hw::Fidelity fidelity,
                             double weakest_light_a) {
  SettlingChain c;
  c.corner_hz = rp.out_corner_hz;
  c.order = rp.out_order;
  if (fidelity == hw::Fidelity::kCircuit) {
    // The drive of the pin-1 filter reaches its new level through the front end (each pulse
    // starts from the state the previous ones left) and the VCO's rate (v2 through tau2):
    // taken in cascade, every part of the step passes all of them (slower than any mix).
    c.taus_s.push_back(phototransistor_slow_tau_s(rp, weakest_light_a));
    char b[96];
    std::snprintf(b, sizeof b, "phototransistor slow mode at %.4g uA", weakest_light_a * 1e6);
    c.names.push_back(b);
    c.taus_s.push_back(1.0 / (2 * std::numbers::pi * rp.highpass_hz));
    c.names.push_back("high-pass 1/(2 pi f_hp)");
    c.taus_s.push_back(1.0 / (2 * std::numbers::pi * rp.amp_pole_hz));
    c.names.push_back("amplifier pole");
    c.taus_s.push_back(rp.r2_ohm * rp.c2_f);
    c.names.push_back("loop filter tau2 = R2 C2");
  }
  c.taus_s.push_back(rp.r3_ohm * rp.c3_f);
  c.names.push_back("tau3 = R3 C3");
  return c;
}

double chain_residual_after(const SettlingChain& chain, double t0_s) {
  const double t_end = t0_s + 40.0 * largest_tau_s(chain), h = grid_step_s(t_end);
  const auto r = chain_residuals(chain, t_end, h);
  double worst = 0;
  for (auto i = std::min(static_cast<std::size_t>(std::floor(t0_s / h)), r.size() - 1);
       i < r.size(); ++i)
    worst = std::max(worst, r[i]);
  return worst;
}

double chain_settle_time_s(const SettlingChain& chain, double residual) {
  const double t_end = 60.0 * largest_tau_s(chain), h = grid_step_s(t_end);
  const auto r = chain_residuals(chain, t_end, h);
  std::size_t last_bad = 0;
  for (std::size_t i = 0; i < r.size(); ++i)
    if (r[i] > residual) last_bad = i + 1;
  return static_cast<double>(last_bad) * h;
}

SteadyDeviation steady_deviation(const hw::ReceiverModel& model, const hw::OpticsParams& optics,
                                 double lsb_v, double lock_threshold_a, double top_a,
                                 double settle_s) {
  SteadyDeviation d;
  const hw::ReceiverParams& rp = model.params;
  const double f_max = model.module.f0_hz * (1.0 + rp.vco_clamp);
  d.settle_s = settle_s;
  d.sample_step_s = std::min(5e-6, 1.0 / (20.0 * f_max));
  const bool ripple = optics.ambient_ripple_a != 0.0 && optics.ambient_ripple_hz > 0.0;
  d.window_s = ripple ? 1.0 / optics.ambient_ripple_hz : 20.0 / model.module.f0_hz;
  d.pulse_a.push_back(0.0);
  for (int k = -18;; ++k) {  // from 1/8 of the lock threshold, 2^(1/6) apart
    const double p = lock_threshold_a * std::pow(2.0, k / 6.0);
    d.pulse_a.push_back(std::min(p, top_a));  // the scope's top is the last level
    if (p >= top_a) break;
  }
  const auto steps = static_cast<long>(std::ceil(d.window_s / d.sample_step_s));
  for (double p : d.pulse_a) {
    auto rx = hw::make_receiver(model, hw::receiver_input(optics, p));
    const double settled = rx->settled_analog_out_v();
    double worst = 0, lo = 1e300, hi = -1e300;
    for (long i = 0; i <= steps; ++i) {
      rx->advance_to(settle_s + static_cast<double>(i) * d.sample_step_s);
      const double e = (rx->analog_out_v() - settled) / lsb_v;
      worst = std::max(worst, std::abs(e));
      lo = std::min(lo, e);
      hi = std::max(hi, e);
    }
    d.deviation.push_back(worst);
    d.peak_to_peak.push_back(hi - lo);
    if (worst > d.worst) {
      d.worst = worst;
      d.worst_pulse_a = p;
    }
    // A sampled maximum misses the true one by at most (1 - cos(pi f dt)) of the swing.
    d.sampling_margin =
        std::max(d.sampling_margin,
                 (1.0 - std::cos(std::numbers::pi * f_max * d.sample_step_s)) * (hi - lo));
  }
  for (std::size_t k = 0; k + 1 < d.deviation.size(); ++k)
    d.grid_margin = std::max(d.grid_margin, std::abs(d.deviation[k + 1] - d.deviation[k]) / 2);
  d.bound = d.worst + d.grid_margin + d.sampling_margin;
  return d;
}

ReceiverSettling receiver_settling(const hw::ReceiverModel& model, const hw::OpticsParams& optics,
                                   double lsb_v, double lock_threshold_a, double top_a,
                                   double window_s) {
  ReceiverSettling r;
  const hw::ReceiverParams& rp = model.params;
  r.swing_counts = swing_v(rp) / lsb_v;
  // Between pulses the phototransistor sees dark current and the ambient at its lowest.
  r.weakest_light_a =
      rp.dark_current_a + std::max(0.0, optics.ambient_dc_a - std::abs(optics.ambient_ripple_a));
  r.chain = settling_chain(rp, model.fidelity, r.weakest_light_a);
  r.residual = chain_residual_after(r.chain, window_s);
  r.transient_counts = r.residual * r.swing_counts;
  // The steady term's runs start once the transient of a full swing is below 0.01 counts.
  const double settle_s = std::max(2e-3, chain_settle_time_s(r.chain, 0.01 / r.swing_counts));
  r.steady = steady_deviation(model, optics, lsb_v, lock_threshold_a, top_a, settle_s);
  r.bound_counts = r.transient_counts + r.steady.bound;
  return r;
}

SettlingBound settling_bound(const scenario::Scenario& sc, SimTime window_min,
                             const std::string& window_derivation, double counts, int threads) {
  SettlingBound s;
  const hw::Fidelity fidelity = sc.sim.fidelity;
  s.fidelity = hw::fidelity_name(fidelity);
  s.window_min = window_min;
  const hw::HardwareModel hwm =
      hw::compile_hardware(sc.hardware, sc.arm.geometry, fidelity, sc.sim.seed);
  const double lsb = hw::Adc(sc.hardware.adc).lsb_v();
  const auto& op = sc.hardware.optics;
  // Pulse photocurrents up to the strongest of the range table (white paper on axis from
  // 0.25 in) scaled to albedo 1, and at least the base tables' top, 64x lock. (The tables
  // themselves now reach each module's ceiling with no clearance, beyond any judged run.)
  const double lock = hwm.calibration.lock_threshold_a;
  double table_top = hw::envelope::kBaseTablePulseRel * lock;
  for (const auto& row : hwm.calibration.range_table)
    table_top = std::max(table_top, row.photocurrent_a / std::max(op.calibration_albedo, 1e-9));
  // And up to the light ceiling of each module (optics_bound.h): whatever the scene, with
  // obstacles kept the judged clearance from the detectors (less the standoff) and the arm's
  // own links as near as they come (module 4's tail pairs see the upper arm from < 1 mm).
  // The range table's target alone misses that: a tail pair reaches 168x lock at theta2 50.
  double obstacle_albedo = 0;
  for (const auto& ob : sc.world.obstacles) obstacle_albedo = std::max(obstacle_albedo, ob.albedo);
  const double floor_m =
      std::max(0.0, checks::required_clearance_m(sc) - sc.hardware.layout.standoff_m);
  const hw::SkinLayout layout(sc.hardware.layout, sc.arm.geometry);
  const std::vector<hw::ModuleCeiling> ceilings = hw::module_light_ceilings(
      hwm.optics, layout, sc.arm.geometry, sc.world.arm_albedo, obstacle_albedo, floor_m);
  const double responsivity = hwm.calibration.responsivity_a;
  std::vector<double> top(hwm.receivers.size(), table_top);
  std::string scope;
  for (std::size_t m = 0; m < top.size(); ++m) {
    const double ceiling_a = responsivity * ceilings.at(m).per_m2;
    if (std::isfinite(ceiling_a)) top[m] = std::max(top[m], ceiling_a);
    char b[300];
    std::snprintf(b, sizeof b,
                  "%s%zu: %.4g /m^2 (pair %d, nearest countable hit %.2f mm) = %.4g uA",
                  m ? ", " : "", m, ceilings[m].per_m2, ceilings[m].pair,
                  ceilings[m].nearest_r_m * 1e3, ceiling_a * 1e6);
    scope += b;
    // The envelope tables stop lower where the circuit could not be integrated above 64x
    // lock (envelope_tables.h); a run given more light stops with an error there, so the
    // bound is for the light a run can be judged at.
    const auto& t = hwm.receivers[m].tables;
    if (t && !t->pulse_grid_a.empty() && top[m] > t->pulse_grid_a.back()) {
      top[m] = t->pulse_grid_a.back();
      std::snprintf(b, sizeof b, " (scanned to the tables' top %.4g uA: beyond it a run stops)",
                    top[m] * 1e6);
      scope += b;
    }
  }
  std::string per_module;
  int worst_module = 0;
  ReceiverSettling w;
  // Each module's runs are independent: threads take the next module, results keep their slot.
  std::vector<ReceiverSettling> per(hwm.receivers.size());
  detail::for_each_module(per.size(), threads, [&](std::size_t m) {
    per[m] = receiver_settling(hwm.receivers[m], op, lsb, lock, top[m], window_min.seconds());
  });
  for (std::size_t m = 0; m < per.size(); ++m) {
    ReceiverSettling& r = per[m];
    char b[160];
    std::snprintf(b, sizeof b, "%s%zu: %.3f (worst %.3f at %.2f x lock, grid to %.1f x)",
                  m ? ", " : "", m, r.steady.bound, r.steady.worst, r.steady.worst_pulse_a / lock,
                  r.steady.pulse_a.back() / lock);
    per_module += b;
    if (m == 0 || r.bound_counts > w.bound_counts) {
      w = std::move(r);
      worst_module = static_cast<int>(m);
    }
  }
  s.swing_counts = w.swing_counts;
  s.residual = w.residual;
  s.transient_counts = w.transient_counts;
  s.steady_counts = w.steady.bound;
  s.bound_counts = w.bound_counts;
  s.settle_time = SimTime::from_seconds(chain_settle_time_s(w.chain, counts / s.swing_counts));

  const SettlingChain& chain = w.chain;
  const SteadyDeviation& d = w.steady;
  std::string poles;
  for (std::size_t i = 0; i < chain.taus_s.size(); ++i)
    poles += (i ? ", " : "") + chain.names[i] + " " + us(chain.taus_s[i]);
  char buf[4096];
  std::snprintf(
      buf, sizeof buf,
      "fidelity %s\n"
      "window from the address latch to the earliest sample = %s (%s)\n"
      "swing = max(out range, 2 x IC4 gain x R3 gm V_L) = %.1f counts (LSB %.2f mV)\n"
      "transient: unit step of the chain %s, then IC4 order %d at %.0f Hz (exact discretisation, "
      "0.1 us grid)\n"
      "  worst residual after the window = %.3g x %.1f counts = %.3f counts\n"
      "  settling to within %.3g counts takes %s\n"
      "scope: pulse photocurrents up to max(64x lock, the range table's strongest at "
      "albedo 1) = %.4g uA and each module's light ceiling = responsivity %.4g A m^2 x max over "
      "its pairs of sum_i w_i / pi max(arm albedo %.2f / r_i^2, obstacle albedo %.2f / max(r_i, "
      "clearance %.2f mm)^2), r_i = ray i's nearest countable hit: %s\n"
      "steady: |analog out - settled| of each module's %s model from %.2f ms after a quiescent "
      "start, every %.2f us over %.3f ms, at pulse photocurrents 0, then 2^(1/6) apart "
      "from 1/8 of the lock threshold %.4g nA to the module's scope (module %d: %zu, to %.1f x "
      "it)\n"
      "  per module (bound = worst + grid margin + sampling margin): %s\n"
      "  module %d: %.3f + %.3f + %.3f = %.3f counts\n"
      "bound = transient %.3f + steady %.3f = %.3f counts",
      s.fidelity.c_str(), format_time(window_min).c_str(), window_derivation.c_str(),
      s.swing_counts, lsb * 1e3, poles.c_str(), chain.order, chain.corner_hz, s.residual,
      s.swing_counts, s.transient_counts, counts, format_time(s.settle_time).c_str(),
      table_top * 1e6, responsivity, sc.world.arm_albedo, obstacle_albedo, floor_m * 1e3,
      scope.c_str(), s.fidelity.c_str(), d.settle_s * 1e3, d.sample_step_s * 1e6, d.window_s * 1e3,
      lock * 1e9, worst_module, d.pulse_a.size(), d.pulse_a.back() / lock, per_module.c_str(),
      worst_module, d.worst, d.grid_margin, d.sampling_margin, d.bound, s.transient_counts,
      s.steady_counts, s.bound_counts);
  s.derivation = buf;
  if (s.steady_counts > counts)
    s.derivation += "\nthe steady term alone exceeds " + std::to_string(counts) +
                    " counts: no dwell meets the constraint at this fidelity";
  return s;
}

}  // namespace skinsim::scheduler::timing
