// The module-interference bench (SYSTEM.md section 11, paper Appendix): light from an
// aggressor module's lit LED reaching a victim module's phototransistor, at the
// aggressor's own frequency and phase, and what it does to the victim's reading.
//
// Bench. The arm stands at (theta1_deg, theta2_deg) in the scenario's world. The foreign
// coupling aggressor LED -> victim detector comes from the optics (foreign_couplings:
// direct line of sight plus one Lambertian bounce off obstacles and the links, whose
// albedo is world.arm_albedo), or is given as a photocurrent. The aggressor's receiver is
// integrated (circuit fidelity) with its own signal at its module table f0 (or victim f0 +
// df_hz) and initial phase victim phase + aggressor_phase_cycles; its one-shot firing times become
// a train of ForeignPulse of amplitude responsivity x coupling. The victim's circuit receiver is
// run twice from the same start: without (baseline) and with the train. One-way: the victim's light
// back into the aggressor is not modelled (swap the roles for the other direction). Only the
// `circuit` fidelity resolves the beat between two frequencies; the `envelope` model has no notion
// of a foreign pulse train, so the bench refuses it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "skinsim/core/sim_time.h"
#include "skinsim/hardware_models/hardware_params.h"
#include "skinsim/hardware_models/receiver.h"
#include "skinsim/models/arm_params.h"
#include "skinsim/models/world_params.h"

namespace skinsim::hardware_models {

// Where a module's own signal comes from: none, a square on the pair's axis (the
// calibration bench), the pair's own coupling at the bench pose (obstacles and links), or
// a given photocurrent.
enum class SignalSource { kNone, kTarget, kPose, kPhotocurrent };
inline constexpr NameTable<SignalSource, 4> kSignalSourceNames{
    {{"none", SignalSource::kNone},
     {"target", SignalSource::kTarget},
     {"pose", SignalSource::kPose},
     {"photocurrent", SignalSource::kPhotocurrent}}};
// The two modules' free-running rates: each its own hardware.modules f0 (the design as
// tabulated), or the aggressor at the victim's f0 + df_hz (a what-if).
enum class RateSource { kModules, kDf };
inline constexpr NameTable<RateSource, 2> kRateSourceNames{
    {{"modules", RateSource::kModules}, {"df", RateSource::kDf}}};
// The foreign light: from the optics at the bench pose, or a given photocurrent.
enum class CouplingSource { kOptics, kPhotocurrent };
inline constexpr NameTable<CouplingSource, 2> kCouplingSourceNames{
    {{"optics", CouplingSource::kOptics}, {"photocurrent", CouplingSource::kPhotocurrent}}};

// What a module's own pair sees (its own LED's light coming back).
struct InterferenceSignalParams {
  SignalSource source = SignalSource::kNone;
  double target_distance_in = 2.5;
  double target_size_in = 2.0;
  double target_albedo = 0.8;
  double photocurrent_a = 0.0;  // for source "photocurrent": the pulse photocurrent
};

struct InterferenceParams {
  int victim_module = 0;
  int victim_pair = -1;  // -1 = auto: the pair the aggressor couples into most
  int aggressor_module = 2;
  int aggressor_pair = -1;  // -1 = auto: the pair that couples into the victim most
  // Bench pose; the angle between the links is 180 - |theta2_deg|. Joint limits are not
  // enforced (facing of the side faces starts beyond them, docs/interference.md).
  double theta1_deg = 0.0;
  double theta2_deg = 153.0;
  // Both f0s from the module table, or (kDf) the aggressor's = victim f0 + df_hz (df_hz is
  // 0 with the table's rates; a scenario giving df_hz chooses kDf, docs/interference.md).
  RateSource rates = RateSource::kModules;
  double df_hz = 0.0;
  double aggressor_phase_cycles = 0.0;  // aggressor's initial VCO phase minus the victim's
  CouplingSource coupling = CouplingSource::kOptics;  // photocurrent: foreign_photocurrent_a
  double coupling_scale = 1.0;  // multiplies the optical coupling (occlusion, what-if)
  double foreign_photocurrent_a = 0.0;
  InterferenceSignalParams victim_signal;
  InterferenceSignalParams aggressor_signal;
  // Time line: samples every sample_period from settle to duration (inclusive).
  SimTime settle = SimTime::ms(5);
  SimTime duration = SimTime::ms(20);
  SimTime sample_period = SimTime::us(50);
};

// Asserts what the schema guarantees (modules and pairs against the layout, the time line);
// InternalError naming the first broken invariant.
void validate_interference(const InterferenceParams& p, const HardwareParams& hw);

// The pairs the bench uses and the light between them.
struct InterferenceGeometry {
  int victim_pair = 0, aggressor_pair = 0;
  double coupling_direct_per_m2 = 0.0, coupling_reflected_per_m2 = 0.0;  // before scale
  bool within_joint_limits = true;
};

// Resolves "auto" pairs: the (victim, aggressor) pair with the largest foreign coupling at
// the pose (first in index order on ties; pair 0 when nothing couples).
InterferenceGeometry interference_geometry(const InterferenceParams& p, const HardwareParams& hw,
                                           const models::ArmParams& arm,
                                           const models::WorldParams& world, std::uint64_t seed);

// One module's receiver samples at the bench's instants.
struct VictimTrace {
  std::vector<double> t_s, analog_out_v, vco_hz;
  std::vector<bool> digital_out;
  double mean_vco_hz = 0.0;  // (phase(duration) - phase(settle)) / (duration - settle)
};

struct InterferenceResult {
  InterferenceGeometry geometry;
  double responsivity_a = 0.0;      // A m^2
  double lock_threshold_a = 0.0;    // the victim's
  double own_photocurrent_a = 0.0;  // victim's own pulse photocurrent
  double foreign_photocurrent_a = 0.0;
  double victim_f0_hz = 0.0, aggressor_f0_hz = 0.0;
  double aggressor_mean_hz = 0.0;   // measured from its pulse train
  double analog_threshold_v = 0.0;  // analog out at the digital threshold (settled)
  ReceiverParams receiver;          // the victim's, IC4 gain calibrated
  std::vector<double> aggressor_pulse_s;
  VictimTrace baseline, with_aggressor;
};

// The whole bench. Throws InputError for bad parameters.
InterferenceResult run_interference(const InterferenceParams& p, const HardwareParams& hw,
                                    const models::ArmParams& arm, const models::WorldParams& world,
                                    std::uint64_t seed);

// Lower level (tests): the rising-edge times of a circuit receiver run alone over
// [0, until_s] with `input`, each found to within ~1 ns from its phase.
std::vector<double> circuit_pulse_times_s(const ReceiverParams& params, const ModuleParams& module,
                                          const ReceiverInput& input, double until_s);
// A victim circuit run with `input` (foreign pulses included), sampled at `t_s`; the mean
// VCO frequency is taken over [t_s.front(), t_s.back()].
VictimTrace circuit_victim_trace(const ReceiverParams& params, const ModuleParams& module,
                                 const ReceiverInput& input, const std::vector<double>& t_s);

// Per-sample comparison of a run with the aggressor against its baseline.
struct InterferenceMetrics {
  int samples = 0;
  double error_counts_max = 0.0;       // max |v - v_baseline| / LSB
  double error_counts_mean_abs = 0.0;  // mean |v - v_baseline| / LSB
  double error_counts_mean = 0.0;      // mean (v - v_baseline) / LSB (+ = reads farther)
  int code_error_max = 0;              // max |code - code_baseline|
  double baseline_code_mean = 0.0;
  int false_digital = 0, missed_digital = 0;  // digital out on/off vs baseline off/on
  int false_analog = 0, missed_analog = 0;    // analog out below/above the threshold level
  double vco_pull_hz = 0.0;                   // mean VCO frequency minus the baseline's
  double vco_dev_max_hz = 0.0;                // max |vco_hz - baseline vco_hz| at the samples
};
InterferenceMetrics interference_metrics(const InterferenceResult& r, const AdcParams& adc);

}  // namespace skinsim::hardware_models
