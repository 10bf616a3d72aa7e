// Outside reference for foreign light: the circuit model and ngspice on the same bench
// with another module's pulse train reaching the phototransistor, (a) at the module's own
// free-running f0 (strong interference, the train may pull the VCO) and (b) at f0 + 300 Hz,
// where the two pulse rates beat inside the output filter's passband, so analog out
// wobbles at the difference frequency (what the envelope model cannot represent). Case (a)
// gives the train to ngspice as a PWL list of the circuit's ForeignPulse list, case (b) as
// a PULSE source; both simulators start in the deck's DC operating point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "skinsim/core/error.h"
#include "skinsim/hardware_models/receiver.h"
#include "skinsim/hardware_models/receiver_circuit.h"
#include "skinsim/hardware_models/spice_deck.h"
#include "spice_run.h"

namespace hm = skinsim::hardware_models;

namespace {

constexpr double kDurationS = 12e-3;
constexpr double kCompareStepS = 50e-6;  // the sample instants compared
constexpr double kToleranceV = 0.010;
constexpr double kWobbleFromS = 2e-3;  // after the start from 5 V has settled
constexpr double kWobbleStepS = 10e-6;

struct Case {
  hm::ModuleParams module;
  hm::ReceiverParams params;
  hm::SpiceBench bench;
  std::vector<hm::ForeignPulse> foreign;  // what the circuit model sees
};

// Own pulse at the nominal level (4x the lock threshold), the calibration ambient, and a
// foreign train of the same amplitude, the module's pulse width and a 30 us delay.
Case make_case(double foreign_hz, bool as_pwl) {
  Case c;
  c.params = hm::with_calibrated_gain(hm::ReceiverParams{}, c.module);
  const double own_a = 4.0 * hm::lock_threshold_photocurrent_a(c.params, c.module);
  c.bench.input.pulse_photocurrent_a = own_a;
  c.bench.input.ambient_a = c.params.calibration_ambient_a;
  c.bench.duration_s = kDurationS;
  hm::ForeignTrain train;
  train.amplitude_a = own_a;
  train.frequency_hz = foreign_hz;
  train.delay_s = 30e-6;
  train.width_s = c.params.pulse_width_s;
  c.foreign = hm::foreign_train_pulses(train, kDurationS);
  if (as_pwl)
    c.bench.input.foreign = c.foreign;
  else
    c.bench.foreign_train = train;
  return c;
}

// Runs ngspice on the case and compares analog out with the circuit every 50 us over the
// whole run; returns the worst difference (V) and fills the ngspice waveform.
double compare(const Case& c, const std::string& name, spice_test::Wave& spice) {
  const auto dir = spice_test::scratch_dir(name);
  const int rc = spice_test::run_ngspice(c.params, c.module, c.bench, dir, spice);
  EXPECT_EQ(rc, 0) << "ngspice failed, see " << dir / "ngspice.log";
  if (rc != 0 || spice.t.size() < 1000) {
    ADD_FAILURE() << "no ngspice waveform";
    return INFINITY;
  }
  EXPECT_NEAR(spice.t.back(), kDurationS, 1e-7);
  hm::ReceiverInput in = c.bench.input;
  in.foreign = c.foreign;
  hm::CircuitReceiver rx(c.params, c.module, in);
  double worst = 0.0, worst_t = 0.0;
  const int n = static_cast<int>(std::lround(kDurationS / kCompareStepS));
  for (int k = 1; k <= n; ++k) {
    const double t = kCompareStepS * k;
    rx.advance_to(t);
    const double d = std::abs(rx.analog_out_v() - spice.at(t));
    if (d > worst) {
      worst = d;
      worst_t = t;
    }
    EXPECT_LT(d, kToleranceV) << name << " at t = " << t << " s";
  }
  ::testing::Test::RecordProperty(name + "_worst_mv", std::to_string(1e3 * worst));
  ::testing::Test::RecordProperty(name + "_worst_at_s", std::to_string(worst_t));
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(dir);
  return worst;
}

// Peak-to-peak of f over [kWobbleFromS, kDurationS], sampled every 10 us.
template <class F>
double peak_to_peak(F f) {
  double lo = INFINITY, hi = -INFINITY;
  for (double t = kWobbleFromS; t <= kDurationS + 1e-12; t += kWobbleStepS) {
    lo = std::min(lo, f(t));
    hi = std::max(hi, f(t));
  }
  return hi - lo;
}

// Upward crossings of the wobble of f over [kWobbleFromS, kDurationS]: the mid level,
// with a hysteresis of a quarter of the peak-to-peak (the pulse ripple cannot trigger it).
template <class F>
std::vector<double> upward_crossings_s(F f) {
  double lo = INFINITY, hi = -INFINITY;
  for (double t = kWobbleFromS; t <= kDurationS + 1e-12; t += kWobbleStepS) {
    lo = std::min(lo, f(t));
    hi = std::max(hi, f(t));
  }
  const double mid = 0.5 * (lo + hi), h = 0.25 * (hi - lo);
  std::vector<double> ups;
  bool low = f(kWobbleFromS) < mid;
  for (double t = kWobbleFromS; t <= kDurationS + 1e-12; t += kWobbleStepS) {
    const double v = f(t);
    if (low && v > mid + h) {
      ups.push_back(t);
      low = false;
    } else if (!low && v < mid - h) {
      low = true;
    }
  }
  return ups;
}

}  // namespace

TEST(SpiceForeign, SameRateTrainAgreesWithNgspice) {
  if (!spice_test::ngspice_on_path()) GTEST_SKIP() << "ngspice is not on PATH";
  const hm::ModuleParams module;
  const Case c = make_case(module.f0_hz, /*as_pwl=*/true);
  spice_test::Wave spice;
  const double worst = compare(c, "same_rate", spice);
  EXPECT_LT(worst, kToleranceV);
  // The train is strong interference: analog out is far from its value without it.
  hm::ReceiverInput quiet = c.bench.input;
  quiet.foreign.clear();
  hm::CircuitReceiver rx(c.params, c.module, quiet);
  double moved = 0.0;
  for (double t = kWobbleFromS; t <= kDurationS + 1e-12; t += kWobbleStepS) {
    rx.advance_to(t);
    moved = std::max(moved, std::abs(spice.at(t) - rx.analog_out_v()));
  }
  EXPECT_GT(moved, 0.2) << "the same-rate train should move analog out by > 200 mV";
  RecordProperty("same_rate_effect_mv", std::to_string(1e3 * moved));
}

TEST(SpiceForeign, BeatAt300HzAgreesWithNgspiceAndWobbles) {
  if (!spice_test::ngspice_on_path()) GTEST_SKIP() << "ngspice is not on PATH";
  const hm::ModuleParams module;
  const double foreign_hz = module.f0_hz + 300.0;
  const Case c = make_case(foreign_hz, /*as_pwl=*/false);
  spice_test::Wave spice;
  const double worst = compare(c, "beat_300hz", spice);
  EXPECT_LT(worst, kToleranceV);

  // Without the train: only the pulse ripple. With it, ngspice's analog out must swing by
  // at least 10x that and 0.5 V: the wobble is real, not the comparison passing on a
  // flat line.
  hm::ReceiverInput quiet = c.bench.input;
  quiet.foreign.clear();
  hm::CircuitReceiver q(c.params, c.module, quiet);
  std::vector<double> quiet_v, with_v;
  for (double t = kWobbleFromS; t <= kDurationS + 1e-12; t += kWobbleStepS) {
    q.advance_to(t);
    quiet_v.push_back(q.analog_out_v());
  }
  const auto [qlo, qhi] = std::minmax_element(quiet_v.begin(), quiet_v.end());
  const double quiet_pp = *qhi - *qlo;
  const double spice_pp = peak_to_peak([&](double t) { return spice.at(t); });
  EXPECT_GT(spice_pp, std::max(10.0 * quiet_pp, 0.5))
      << "quiet " << quiet_pp << " V, with the train " << spice_pp << " V";

  // The wobble is the beat: over the n whole periods of ngspice's wobble, the circuit's VCO
  // must slip exactly n cycles against the train (within 2 %). The VCO is pulled towards
  // the train (frequency-modulated at the beat), so the beat is somewhat below 300 Hz:
  // it must lie in 200-320 Hz.
  const std::vector<double> ups = upward_crossings_s([&](double t) { return spice.at(t); });
  ASSERT_GE(ups.size(), 2u) << "ngspice's analog out shows no wobble";
  const double periods = static_cast<double>(ups.size() - 1);
  const double spice_beat_hz = periods / (ups.back() - ups.front());
  hm::ReceiverInput with_train = c.bench.input;
  with_train.foreign = c.foreign;
  hm::CircuitReceiver rx(c.params, c.module, with_train);
  rx.advance_to(ups.front());
  const double phase_from = rx.phase_cycles();
  rx.advance_to(ups.back());
  const double vco_cycles = rx.phase_cycles() - phase_from;
  const double train_cycles = foreign_hz * (ups.back() - ups.front());
  EXPECT_NEAR(train_cycles - vco_cycles, periods, 0.02 * periods);
  EXPECT_GT(spice_beat_hz, 200.0);
  EXPECT_LT(spice_beat_hz, 320.0);
  const double vco_hz = vco_cycles / (ups.back() - ups.front());
  RecordProperty("quiet_pp_mv", std::to_string(1e3 * quiet_pp));
  RecordProperty("spice_pp_mv", std::to_string(1e3 * spice_pp));
  RecordProperty("circuit_mean_vco_hz", std::to_string(vco_hz));
  RecordProperty("spice_beat_hz", std::to_string(spice_beat_hz));
  RecordProperty("slipped_cycles", std::to_string(train_cycles - vco_cycles));
  RecordProperty("beat_periods", std::to_string(periods));
}

TEST(SpiceForeign, TrainPulsesFollowTheClosedForm) {
  hm::ForeignTrain train;
  train.amplitude_a = 1e-7;
  train.frequency_hz = 10300.0;
  train.delay_s = 30e-6;
  train.width_s = 5e-6;
  const auto pulses = hm::foreign_train_pulses(train, kDurationS);
  // Pulses start at delay + k / f for every k with a start before the end.
  const auto expected =
      static_cast<std::size_t>(std::ceil((kDurationS - train.delay_s) * train.frequency_hz));
  ASSERT_EQ(pulses.size(), expected);
  for (std::size_t k = 0; k < pulses.size(); ++k) {
    EXPECT_NEAR(pulses[k].start_s, train.delay_s + static_cast<double>(k) / train.frequency_hz,
                1e-15);
    EXPECT_NEAR(pulses[k].end_s - pulses[k].start_s, train.width_s, 1e-15);
    EXPECT_EQ(pulses[k].amplitude_a, train.amplitude_a);
  }
  EXPECT_TRUE(hm::foreign_train_pulses(hm::ForeignTrain{}, kDurationS).empty());
  hm::ForeignTrain wide = train;
  wide.width_s = 1.0 / train.frequency_hz;  // would overlap the next pulse
  EXPECT_THROW(hm::foreign_train_pulses(wide, kDurationS), skinsim::InputError);
  hm::ForeignTrain no_rate = train;
  no_rate.frequency_hz = 0.0;
  EXPECT_THROW(hm::foreign_train_pulses(no_rate, kDurationS), skinsim::InputError);
}
