// Interference bench: the aggressor's pulse train, the victim's baseline and perturbed
// circuit runs (see interference.h).
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "interference_internal.h"
#include "skinsim/core/error.h"
#include "skinsim/core/units.h"
#include "skinsim/hardware_models/interference.h"
#include "skinsim/hardware_models/interference_calibration.h"
#include "skinsim/hardware_models/optics.h"
#include "skinsim/hardware_models/optics_calibration.h"
#include "skinsim/hardware_models/receiver_blocks.h"
#include "skinsim/hardware_models/receiver_circuit.h"
#include "skinsim/hardware_models/skin_layout.h"
#include "skinsim/models/world.h"

namespace skinsim::hardware_models {
namespace {

// Grid points per nominal VCO cycle at which the aggressor's phase is sampled to locate
// its rising edges (quadratic interpolation; the phase is smooth between edges).
constexpr int kPhaseSamplesPerCycle = 16;

// The pulse photocurrent a module's own pair sees (signal `s` of `pair`).
double own_photocurrent_a(const InterferenceSignalParams& s, int module, int pair,
                          const InterferenceParams& p, const HardwareParams& hw,
                          const models::ArmParams& arm, const models::WorldParams& world_params,
                          double responsivity_a, const Optics& optics) {
  if (s.source == SignalSource::kNone) return 0.0;
  if (s.source == SignalSource::kPhotocurrent) return s.photocurrent_a;
  if (s.source == SignalSource::kTarget) {
    const BenchTarget t{units::in_to_m(s.target_distance_in), units::in_to_m(s.target_size_in),
                        s.target_albedo, 0.0, false};
    return responsivity_a * bench_coupling(optics, hw.layout, t).total();
  }
  const SkinLayout layout(hw.layout, arm.geometry);
  models::World world(world_params, arm.geometry);
  const models::JointAngles q = models::from_degrees(p.theta1_deg, p.theta2_deg);
  world.set_arm_pose(q);
  const PairPose pose = layout.pose(world.kinematics(), q, layout.site(module, pair).index);
  return responsivity_a *
         optics.coupling(world, pose.led, pose.detector, models::kRayAll, false).total();
}

// The sample instants settle, settle + period, ... <= duration, in seconds.
std::vector<double> sample_instants_s(const InterferenceParams& p) {
  std::vector<double> t;
  for (SimTime s = p.settle; s <= p.duration; s += p.sample_period) t.push_back(s.seconds());
  return t;
}

}  // namespace

std::vector<double> circuit_pulse_times_s(const ReceiverParams& params, const ModuleParams& module,
                                          const ReceiverInput& input, double until_s) {
  CircuitReceiver rx(params, module, input);
  std::vector<double> fires;
  if (module.phase0 == std::floor(module.phase0)) fires.push_back(0.0);  // fires at t = 0
  const double dt = 1.0 / (kPhaseSamplesPerCycle * module.f0_hz);
  // The last three (t, phase) samples for the quadratic through them.
  double t0 = 0.0, p0 = rx.phase_cycles(), t1 = 0.0, p1 = p0;
  bool have_two = false;
  long pulses = rx.pulses_fired();
  for (long k = 1;; ++k) {
    const double t = std::min(until_s, static_cast<double>(k) * dt);
    rx.advance_to(t);
    const double ph = rx.phase_cycles();
    const long fired = rx.pulses_fired();
    for (long n = pulses; n < fired; ++n) {
      // The integer crossed: the first one above p1 (one per grid step at most).
      const double target = std::floor(p1) + 1.0 + static_cast<double>(n - pulses);
      double tc = t1 + (target - p1) / (ph - p1) * (t - t1);  // linear
      if (have_two) {
        // Quadratic through (t0,p0), (t1,p1), (t,ph), solved by two Newton steps from tc.
        for (int it = 0; it < 2; ++it) {
          const double l0 = (tc - t1) * (tc - t) / ((t0 - t1) * (t0 - t));
          const double l1 = (tc - t0) * (tc - t) / ((t1 - t0) * (t1 - t));
          const double l2 = (tc - t0) * (tc - t1) / ((t - t0) * (t - t1));
          const double d0 = ((tc - t1) + (tc - t)) / ((t0 - t1) * (t0 - t));
          const double d1 = ((tc - t0) + (tc - t)) / ((t1 - t0) * (t1 - t));
          const double d2 = ((tc - t0) + (tc - t1)) / ((t - t0) * (t - t1));
          const double f = p0 * l0 + p1 * l1 + ph * l2 - target;
          const double df = p0 * d0 + p1 * d1 + ph * d2;
          if (df > 0.0) tc -= f / df;
        }
        tc = std::clamp(tc, t1, t);
      }
      fires.push_back(tc);
    }
    pulses = fired;
    t0 = t1;
    p0 = p1;
    t1 = t;
    p1 = ph;
    have_two = k >= 2;
    if (t >= until_s) break;
  }
  return fires;
}

VictimTrace circuit_victim_trace(const ReceiverParams& params, const ModuleParams& module,
                                 const ReceiverInput& input, const std::vector<double>& t_s) {
  if (t_s.empty()) throw InputError("circuit_victim_trace: no sample instants");
  CircuitReceiver rx(params, module, input);
  VictimTrace tr;
  double phase_first = 0.0;
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    rx.advance_to(t_s[i]);
    if (i == 0) phase_first = rx.phase_cycles();
    tr.t_s.push_back(t_s[i]);
    tr.analog_out_v.push_back(rx.analog_out_v());
    tr.vco_hz.push_back(rx.vco_hz());
    tr.digital_out.push_back(rx.digital_out());
  }
  const double window = t_s.back() - t_s.front();
  tr.mean_vco_hz = window > 0.0 ? (rx.phase_cycles() - phase_first) / window : rx.vco_hz();
  return tr;
}

namespace {

// The whole bench, calibrated here unless `given` holds calibrate_interference's result.
InterferenceResult run_bench(const InterferenceParams& p, const HardwareParams& hw,
                             const models::ArmParams& arm, const models::WorldParams& world,
                             std::uint64_t seed, const OpticsCalibration* given) {
  validate_interference(p, hw);
  InterferenceResult r;
  ModuleParams victim = hw.modules[static_cast<std::size_t>(p.victim_module)];
  ModuleParams aggressor = victim;
  aggressor.f0_hz = p.rates == RateSource::kModules
                        ? hw.modules[static_cast<std::size_t>(p.aggressor_module)].f0_hz
                        : victim.f0_hz + p.df_hz;
  aggressor.phase0 = victim.phase0 + p.aggressor_phase_cycles;
  r.victim_f0_hz = victim.f0_hz;
  r.aggressor_f0_hz = aggressor.f0_hz;
  validate_receiver_params(hw.receiver, victim);
  validate_receiver_params(hw.receiver, aggressor);

  // One ray bundle for the calibration, the geometry and both pairs' own light.
  const Optics optics(hw.optics, hw.layout, seed);
  std::optional<OpticsCalibration> own;
  const OpticsCalibration& cal =
      given ? *given : own.emplace(calibrate_optical_scale(hw, victim, optics));
  r.receiver = cal.receiver;
  r.responsivity_a = cal.responsivity_a;
  r.lock_threshold_a = cal.lock_threshold_a;
  r.analog_threshold_v = blocks::output_clamp_v(
      r.receiver, blocks::output_stage_input_v(
                      r.receiver, r.receiver.v1_quiescent_v + digital_threshold_v(r.receiver)));

  if (p.coupling == CouplingSource::kOptics) {
    r.geometry = detail::interference_geometry(p, hw, arm, world, optics);
    r.foreign_photocurrent_a =
        r.responsivity_a * p.coupling_scale *
        (r.geometry.coupling_direct_per_m2 + r.geometry.coupling_reflected_per_m2);
  } else {
    r.geometry.victim_pair = std::max(0, p.victim_pair);
    r.geometry.aggressor_pair = std::max(0, p.aggressor_pair);
    r.geometry.within_joint_limits = true;
    r.foreign_photocurrent_a = p.foreign_photocurrent_a;
  }
  r.own_photocurrent_a =
      own_photocurrent_a(p.victim_signal, p.victim_module, r.geometry.victim_pair, p, hw, arm,
                         world, r.responsivity_a, optics);
  const double aggressor_own_a =
      own_photocurrent_a(p.aggressor_signal, p.aggressor_module, r.geometry.aggressor_pair, p, hw,
                         arm, world, r.responsivity_a, optics);

  // The aggressor's LED pulses at its own frequency and phase.
  const double t_end = p.duration.seconds();
  r.aggressor_pulse_s = circuit_pulse_times_s(r.receiver, aggressor,
                                              receiver_input(hw.optics, aggressor_own_a), t_end);
  if (r.aggressor_pulse_s.size() >= 2)
    r.aggressor_mean_hz = static_cast<double>(r.aggressor_pulse_s.size() - 1) /
                          (r.aggressor_pulse_s.back() - r.aggressor_pulse_s.front());

  const std::vector<double> t_s = sample_instants_s(p);
  ReceiverInput in = receiver_input(hw.optics, r.own_photocurrent_a);
  r.baseline = circuit_victim_trace(r.receiver, victim, in, t_s);
  if (r.foreign_photocurrent_a > 0.0)
    for (double t : r.aggressor_pulse_s)
      in.foreign.push_back({t, t + r.receiver.pulse_width_s, r.foreign_photocurrent_a});
  // An independent second run even without foreign light (the baseline is not copied), so
  // zero coupling giving zero error is a property of the runs, not of this function.
  r.with_aggressor = circuit_victim_trace(r.receiver, victim, in, t_s);
  return r;
}

}  // namespace

InterferenceResult run_interference(const InterferenceParams& p, const HardwareParams& hw,
                                    const models::ArmParams& arm, const models::WorldParams& world,
                                    std::uint64_t seed) {
  return run_bench(p, hw, arm, world, seed, nullptr);
}

InterferenceResult run_interference(const InterferenceParams& p, const HardwareParams& hw,
                                    const models::ArmParams& arm, const models::WorldParams& world,
                                    std::uint64_t seed, const OpticsCalibration& calibration) {
  return run_bench(p, hw, arm, world, seed, &calibration);
}

OpticsCalibration calibrate_interference(const InterferenceParams& p, const HardwareParams& hw,
                                         std::uint64_t seed) {
  validate_interference(p, hw);
  return calibrate_optical_scale(hw, hw.modules[static_cast<std::size_t>(p.victim_module)],
                                 Optics(hw.optics, hw.layout, seed));
}

}  // namespace skinsim::hardware_models
