// Writes the receiver bench as an ngspice netlist (see spice_deck.h).
#include "skinsim/hardware_models/spice_deck.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <utility>
#include <vector>

#include "skinsim/core/error.h"
#include "skinsim/hardware_models/receiver_blocks.h"
#include "skinsim/hardware_models/receiver_fields.h"

namespace skinsim::hardware_models {
namespace {

// Writes the PWL current source of a ForeignPulse list (a level change at each edge,
// ramped over kSpiceForeignEdgeS from the edge on); nothing for an empty list.
void write_foreign_pwl(std::ostream& o, const std::vector<ForeignPulse>& pulses) {
  if (pulses.empty()) return;
  std::vector<std::pair<double, double>> edges;  // (time, level change)
  for (const auto& f : pulses) {
    if (!(f.end_s > f.start_s) || !std::isfinite(f.start_s) || !std::isfinite(f.end_s) ||
        !std::isfinite(f.amplitude_a))
      throw InputError("spice_deck: a foreign pulse needs finite start_s < end_s and amplitude");
    edges.emplace_back(f.start_s, f.amplitude_a);
    edges.emplace_back(f.end_s, -f.amplitude_a);
  }
  std::stable_sort(edges.begin(), edges.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  double level = 0.0;
  std::size_t k = 0;
  for (; k < edges.size() && edges[k].first <= 0.0; ++k) level += edges[k].second;
  std::vector<std::pair<double, double>> pts{{0.0, level}};
  while (k < edges.size()) {
    const double t = edges[k].first;
    double after = level;
    for (; k < edges.size() && edges[k].first == t; ++k) after += edges[k].second;
    if (t < pts.back().first)
      throw InputError("spice_deck: foreign light edges closer than 1 ns cannot be written");
    if (t > pts.back().first) pts.emplace_back(t, level);
    pts.emplace_back(t + kSpiceForeignEdgeS, after);
    level = after;
  }
  o << "* foreign light (ForeignPulse list): " << pulses.size() << " pulses\n";
  o << "Iflist ncol nbase PWL(";
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i % 4 == 0) o << "\n+";
    o << " " << pts[i].first << " " << pts[i].second;
  }
  o << ")\n";
}

// Writes the PULSE current source of a periodic train; nothing for amplitude 0.
void write_foreign_train(std::ostream& o, const ForeignTrain& f) {
  validate_foreign_train(f);
  if (f.amplitude_a == 0.0) return;
  const double period_s = 1.0 / f.frequency_hz, tr = kSpiceForeignEdgeS;
  o << "* foreign light (periodic train): " << f.amplitude_a << " A at " << f.frequency_hz
    << " Hz, delay " << f.delay_s << " s, width " << f.width_s << " s\n";
  o << "Iftrain ncol nbase PULSE(0 " << f.amplitude_a << " " << f.delay_s << " " << tr << " " << tr
    << " " << f.width_s - tr << " " << period_s << ")\n";
}

}  // namespace

void validate_foreign_train(const ForeignTrain& f) {
  if (!(f.amplitude_a >= 0.0) || !std::isfinite(f.amplitude_a))
    throw InputError("foreign train: amplitude_a must be >= 0 and finite");
  if (f.amplitude_a == 0.0) return;
  if (!(f.frequency_hz > 0.0) || !std::isfinite(f.frequency_hz))
    throw InputError("foreign train: frequency_hz must be > 0 and finite");
  if (!(f.delay_s >= 0.0) || !std::isfinite(f.delay_s))
    throw InputError("foreign train: delay_s must be >= 0 and finite");
  if (!(f.width_s > kSpiceForeignEdgeS) || !(f.width_s < 1.0 / f.frequency_hz - kSpiceForeignEdgeS))
    throw InputError("foreign train: width_s must lie between 1 ns and the period minus 1 ns");
}

std::vector<ForeignPulse> foreign_train_pulses(const ForeignTrain& f, double end_s) {
  validate_foreign_train(f);
  std::vector<ForeignPulse> out;
  if (f.amplitude_a == 0.0) return out;
  const double period_s = 1.0 / f.frequency_hz;
  if ((end_s - f.delay_s) / period_s > 1e8)
    throw InputError("foreign train: more than 1e8 pulses requested");
  for (long k = 0;; ++k) {
    const double t = f.delay_s + static_cast<double>(k) * period_s;  // as ngspice's PULSE
    if (!(t < end_s)) break;
    out.push_back({t, t + f.width_s, f.amplitude_a});
  }
  return out;
}

std::string spice_deck(const ReceiverParams& p, const ModuleParams& m, const SpiceBench& b) {
  if (p.out_gain <= 0.0) throw InputError("spice_deck: out_gain must be calibrated (> 0)");
  validate_receiver_params(p, m);
  const double two_pi = 2.0 * std::numbers::pi;
  const double kelvin = p.thermal_voltage_v / 8.617333262e-5;  // Vt = kT/q
  const double celsius = kelvin - 273.15;
  const ReceiverInput& in = b.input;
  const blocks::PhototransistorDc dc =
      blocks::phototransistor_dc(p, p.dark_current_a + in.ambient_a);
  const double r_hp = 10e3, c_hp = 1.0 / (two_pi * p.highpass_hz * r_hp);
  const double r_a = 1e3, c_a = 1.0 / (two_pi * p.amp_pole_hz * r_a);
  const double w = two_pi * p.out_corner_hz;
  const double y0 = blocks::output_stage_input_v(p, p.v1_quiescent_v);
  std::ostringstream o;
  o.precision(17);
  o << "* skinsim receiver bench (SYSTEM.md section 5), written by skinsim\n";
  for_each_receiver_field(
      p, [&](const char* name, double v) { o << "* " << name << " = " << v << "\n"; });
  o << "* module f0_hz = " << m.f0_hz << ", phase0 = " << m.phase0 << "\n";
  o << "* input: pulse " << in.pulse_photocurrent_a << " A, ambient " << in.ambient_a
    << " A, ripple " << in.ambient_ripple_a << " A at " << in.ambient_ripple_hz << " Hz\n";
  if (!in.foreign.empty() || b.foreign_train.amplitude_a != 0.0)
    o << "* foreign light: in parallel with the photocurrent, collector -> base\n";
  o << ".options TEMP=" << celsius << " TNOM=" << celsius
    << " RELTOL=1e-6 ABSTOL=1e-15 VNTOL=1e-9\n";
  o << "* 1 phototransistor, collector at vcc, photocurrent collector -> base\n";
  o << "VCC ncol 0 DC " << p.vcc_v << "\n";
  // The constant junction capacitances are linear capacitors across the BJT's terminals
  // (the same thing as CJE, CJC with MJE = MJC = 0: the model has no series resistances).
  // Capacitors start from the .ic node voltages under UIC; with the BJT's own CJE, CJC
  // and a consistent .ic, ngspice-39's first step failed to converge (also with IC=).
  o << "Q1 ncol nbase nemit QPH\n";
  o << ".model QPH NPN(IS=" << p.is_a << " BF=" << p.beta_f << " BR=" << p.beta_r << ")\n";
  o << "Cje nbase nemit " << p.cje_f << "\nCjc nbase ncol " << p.cjc_f << "\n";
  o << "Bph ncol nbase I = " << p.dark_current_a << " + " << in.ambient_a << " + "
    << in.ambient_ripple_a << "*sin(" << two_pi * in.ambient_ripple_hz << "*time) + "
    << in.pulse_photocurrent_a << "*v(nled)\n";
  write_foreign_pwl(o, in.foreign);
  write_foreign_train(o, b.foreign_train);
  o << "* 2 load\nRL nemit 0 " << p.load_ohm << "\n";
  o << "* 3 high-pass (buffered so it does not load the emitter)\n";
  o << "Bbuf nbuf 0 V = v(nemit)\nChp nbuf nhp " << c_hp << "\nRhp nhp 0 " << r_hp << "\n";
  o << "* 4 amplifier: gain, smooth rails, single pole\n";
  o << "Bamp nat 0 V = " << p.amp_rail_v << "*tanh(" << p.amp_gain / p.amp_rail_v
    << "*v(nhp))\nRa nat na " << r_a << "\nCa na 0 " << c_a << "\n";
  o << "* 5 limiter\nBlim nvin 0 V = " << p.limiter_v << "*tanh(v(na)/" << p.limiter_v << ")\n";
  o << "* 6 VCO: phase in cycles = integral of the clamped frequency (1 F integrator)\n";
  o << "Bf 0 nphi I = " << m.f0_hz << "*min(max(1 + " << p.kv_per_v << "*(v(nv2) - "
    << p.v2_quiescent_v << "), " << 1.0 - p.vco_clamp << "), " << 1.0 + p.vco_clamp << ")\n";
  o << "Cphi nphi 0 1\n";
  // The one-shot's width is a time, so the deck needs the phase pulse_width_s ago: a
  // matched lossless line (Z0 = 1 ohm, both ends terminated) delivers v(nphi)(t - TD) / 2.
  // (LED on while frac(phi) < pulse_width * f(t) instead makes each pulse ~0.17 % too long
  // when v2 steps during it: a 0.03 Hz VCO offset, visible as drift in a beat.) Before
  // t = TD the line holds its initial value: phase0, or just below it when phase0 is a
  // whole cycle (the circuit fires its one-shot at t = 0 only then).
  const double past_phase = m.phase0 == std::floor(m.phase0) ? m.phase0 - 0.5 : m.phase0;
  o << "* 7 one-shot: LED on while a whole-cycle phase crossing lies in (t - pulse_width, t]\n";
  o << "Bphs nphs 0 V = v(nphi)\nRphs nphs nphb 1\n";
  o << "Tdel nphb 0 nphd 0 Z0=1 TD=" << p.pulse_width_s << " IC=" << 0.5 * past_phase << ","
    << 0.5 * past_phase << "," << 0.5 * past_phase << "," << -0.5 * past_phase << "\n";
  o << "Rphd nphd 0 1\n";
  o << "Bled nled 0 V = u(floor(v(nphi)) - floor(2*v(nphd)) - 0.5)\n";
  o << "* 8 phase detector + loop filter (pin 2)\n";
  o << "Bv2 0 nv2 I = " << p.gm_a_v << "*v(nvin)*sgn(sin(" << two_pi << "*v(nphi)))\n";
  o << "R2 nv2 nv20 " << p.r2_ohm << "\nC2 nv2 0 " << p.c2_f << "\nV20 nv20 0 DC "
    << p.v2_quiescent_v << "\n";
  o << "* 9 quadrature detector + output filter (pin 1)\n";
  o << "Bv1 0 nv1 I = " << p.gm_a_v << "*v(nvin)*sgn(cos(" << two_pi << "*v(nphi)))\n";
  o << "R3 nv1 nv10 " << p.r3_ohm << "\nC3 nv1 0 " << p.c3_f << "\nV10 nv10 0 DC "
    << p.v1_quiescent_v << "\n";
  o << "* 10 output stage IC4: inverting gain and offset, low-pass, clamp\n";
  o << "Bu nu 0 V = " << p.out_offset_v << " - " << p.out_gain << "*(v(nv1) - " << p.v1_quiescent_v
    << ")\n";
  if (p.out_order == 1) {
    o << "By 0 ny I = " << w << "*(v(nu) - v(ny))\nCy ny 0 1\n";
  } else {
    o << "By 0 ny I = v(nyd)\nCy ny 0 1\n";
    o << "Byd 0 nyd I = " << w * w << "*(v(nu) - v(ny)) - " << std::numbers::sqrt2 * w
      << "*v(nyd)\nCyd nyd 0 1\n";
  }
  o << "Bout nout 0 V = min(max(v(ny), " << p.out_min_v << "), " << p.out_max_v << ")\n";
  // v(ncol) too: a node .ic leaves out counts as 0 V in the capacitors' initial voltages.
  o << ".ic v(ncol)=" << p.vcc_v << " v(nbase)=" << dc.vb << " v(nemit)=" << dc.ve
    << " v(nbuf)=" << dc.ve << " v(nhp)=0"
    << " v(nat)=0 v(na)=0 v(nphi)=" << m.phase0 << " v(nv2)=" << p.v2_quiescent_v
    << " v(nv1)=" << p.v1_quiescent_v << " v(ny)=" << y0 << (p.out_order == 2 ? " v(nyd)=0" : "")
    << "\n";
  o << ".control\nset filetype=ascii\nset wr_singlescale\n";
  o << "tran " << b.max_step_s << " " << b.duration_s << " 0 " << b.max_step_s << " uic\n";
  if (!b.output_file.empty()) o << "wrdata " << b.output_file << " v(nout) v(nv1) v(nv2)\n";
  o << "quit\n.endc\n.end\n";
  return o.str();
}

}  // namespace skinsim::hardware_models
