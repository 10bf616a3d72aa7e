// The envelope receiver against the circuit it is calibrated from: within 2 ADC counts
// (8 bit, 0-5 V) at every sample instant of a distance sweep, an ambient step and a pair
// switch, sampled like the reference poll (end of each 1.25 ms dwell).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "skinsim/hardware_models/receiver.h"

namespace hm = skinsim::hardware_models;

namespace {

constexpr double kCountV = 5.0 / 255.0;
constexpr double kDwellS = 1.25e-3;
const double kRippleA = hm::OpticsParams{}.ambient_ripple_a;  // reference lamp ripple

struct Step {
  double pulse_a, ambient_a;
};

// Runs both fidelities through the dwell sequence; returns the worst |difference|.
double worst_difference_v(const std::vector<Step>& steps, double ripple_a) {
  const hm::ModuleParams module;
  const hm::ReceiverParams params = hm::with_calibrated_gain(hm::ReceiverParams{}, module);
  hm::ReceiverInput in;
  in.ambient_a = steps.front().ambient_a;
  in.ambient_ripple_a = ripple_a;
  auto circuit = hm::make_receiver(params, module, hm::Fidelity::kCircuit, in);
  auto envelope = hm::make_receiver(params, module, hm::Fidelity::kEnvelope, in);
  double worst = 0.0;
  double t = 0.0;
  for (const Step& s : steps) {
    in.pulse_photocurrent_a = s.pulse_a;
    in.ambient_a = s.ambient_a;
    circuit->set_input(in);
    envelope->set_input(in);
    t += kDwellS;
    circuit->advance_to(t);
    envelope->advance_to(t);
    const double d = circuit->analog_out_v() - envelope->analog_out_v();
    EXPECT_LE(std::abs(d), 2.0 * kCountV)
        << "t = " << t << " pulse " << s.pulse_a << " A ambient " << s.ambient_a << " A: circuit "
        << circuit->analog_out_v() << " V envelope " << envelope->analog_out_v() << " V";
    worst = std::max(worst, std::abs(d));
  }
  return worst;
}

double lock_a() {
  const hm::ReceiverParams p;
  return hm::lock_threshold_photocurrent_a(p, hm::ModuleParams{});
}

TEST(EnvelopeReceiver, DistanceSweepWithin2Counts) {
  const double th = lock_a(), amb = hm::ReceiverParams{}.calibration_ambient_a;
  std::vector<Step> steps;
  for (double r :
       {0.0, 0.7, 1.0, 1.4, 2.0, 2.8, 4.0, 5.6, 8.0, 11.0, 16.0, 11.0, 8.0, 4.0, 2.0, 1.0, 0.0})
    steps.push_back({r * th, amb});
  const double worst = worst_difference_v(steps, kRippleA);
  RecordProperty("worst_counts", std::to_string(worst / kCountV));
}

// Ambient steps of +-50 % with the reference 120 Hz ripple on.
TEST(EnvelopeReceiver, AmbientStepWithin2Counts) {
  const double th = lock_a();
  std::vector<Step> steps;
  for (int k = 0; k < 4; ++k) steps.push_back({4.0 * th, 2e-6});
  for (int k = 0; k < 4; ++k) steps.push_back({4.0 * th, 3e-6});
  for (int k = 0; k < 4; ++k) steps.push_back({4.0 * th, 1.5e-6});
  const double worst = worst_difference_v(steps, kRippleA);
  RecordProperty("worst_counts", std::to_string(worst / kCountV));
}

// Pair switches between a weak, a strong and no reflection, ripple on.
TEST(EnvelopeReceiver, PairSwitchWithin2Counts) {
  const double th = lock_a(), amb = hm::ReceiverParams{}.calibration_ambient_a;
  std::vector<Step> steps;
  for (int k = 0; k < 6; ++k) {
    steps.push_back({1.0 * th, amb});
    steps.push_back({8.0 * th, amb});
    steps.push_back({0.0, amb});
  }
  const double worst = worst_difference_v(steps, kRippleA);
  RecordProperty("worst_counts", std::to_string(worst / kCountV));
}

}  // namespace

namespace {

// The envelope's closed-form steps compose: 1.25 ms in 40 uneven steps (more distinct
// step lengths than its propagator cache holds) equals one 1.25 ms step, ripple on.
TEST(EnvelopeReceiver, UnevenStepsComposeToOneStep) {
  const hm::ModuleParams module;
  const hm::ReceiverParams params = hm::with_calibrated_gain(hm::ReceiverParams{}, module);
  hm::ReceiverInput in;
  in.ambient_a = params.calibration_ambient_a;
  in.ambient_ripple_a = kRippleA;
  auto one = hm::make_receiver(params, module, hm::Fidelity::kEnvelope, in);
  auto many = hm::make_receiver(params, module, hm::Fidelity::kEnvelope, in);
  in.pulse_photocurrent_a = 4.0 * lock_a();
  one->set_input(in);
  many->set_input(in);
  one->advance_to(kDwellS);
  double t = 0.0;
  for (int k = 1; k <= 40; ++k)
    many->advance_to(t = std::min(kDwellS, t + 1e-6 * (k % 13 + 1) * 4.5));
  many->advance_to(kDwellS);
  EXPECT_NEAR(one->analog_out_v(), many->analog_out_v(), 1e-6);  // Pade round-off ~1e-7
  EXPECT_NEAR(one->v1_v(), many->v1_v(), 1e-8);
  EXPECT_NEAR(one->v2_v(), many->v2_v(), 1e-8);
  EXPECT_LT(std::abs(one->analog_out_v() - 5.0), 5.0);  // it moved: the signal is on
}

// A state exactly on its particular solution is carried without the propagator: it must
// still follow the ripple, and leave when the input changes just as a receiver that never
// settled does (the same linear solution, to rounding).
TEST(EnvelopeReceiver, ExactlySettledStateFollowsRippleAndNewInput) {
  const hm::ModuleParams module;
  const hm::ReceiverParams params = hm::with_calibrated_gain(hm::ReceiverParams{}, module);
  for (const double ripple_a : {0.0, kRippleA}) {
    hm::ReceiverInput in;
    in.ambient_a = params.calibration_ambient_a;
    in.ambient_ripple_a = ripple_a;
    in.pulse_photocurrent_a = 2.0 * lock_a();
    auto settled = hm::make_receiver(params, module, hm::Fidelity::kEnvelope, in);
    auto moving = hm::make_receiver(params, module, hm::Fidelity::kEnvelope, in);
    // `moving` is kicked and comes back only to rounding, in short steps.
    hm::ReceiverInput kick = in;
    kick.pulse_photocurrent_a = 6.0 * lock_a();
    moving->set_input(kick);
    moving->advance_to(0.2e-3);
    moving->set_input(in);
    for (double tm = 0.2e-3; tm < 1.0; tm += 0.7e-3) moving->advance_to(tm);
    double t = 1.0;  // many time constants: `settled` is then exactly on its solution
    settled->advance_to(t);
    std::vector<double> outs;
    for (int k = 0; k < 400; ++k) {  // 2 s more in uneven steps
      t += 1e-3 * (1.0 + 0.37 * (k % 7));
      settled->advance_to(t);
      outs.push_back(settled->analog_out_v());
    }
    const auto [lo, hi] = std::minmax_element(outs.begin(), outs.end());
    if (ripple_a > 0.0)
      EXPECT_GT(*hi - *lo, 1e-6) << "the settled output must follow the ripple";
    else
      EXPECT_EQ(*hi, *lo) << "a settled output without ripple is constant";
    moving->advance_to(t);
    EXPECT_NEAR(moving->analog_out_v(), settled->analog_out_v(), 1e-9);
    // A new input: both leave their settled state the same way.
    in.pulse_photocurrent_a = 0.5 * lock_a();
    settled->set_input(in);
    moving->set_input(in);
    const double before = settled->analog_out_v(), v1_before = settled->v1_v();
    auto target = hm::make_receiver(params, module, hm::Fidelity::kEnvelope, in);
    target->advance_to(1.0);  // v1 settled at the new input
    const double tau3_s = params.r3_ohm * params.c3_f;
    for (double dt : {1e-5, 3e-4, 1.25e-3, 5e-3}) {
      settled->advance_to(t + dt);
      moving->advance_to(t + dt);
      if (ripple_a == 0.0) {  // v1 relaxes with tau3 to its new settled value (closed form)
        const double v1_expected =
            target->v1_v() + (v1_before - target->v1_v()) * std::exp(-dt / tau3_s);
        EXPECT_NEAR(settled->v1_v(), v1_expected, 1e-9) << dt;
      }
      EXPECT_NEAR(moving->analog_out_v(), settled->analog_out_v(), 1e-9) << dt;
      EXPECT_NEAR(moving->v1_v(), settled->v1_v(), 1e-9) << dt;
      EXPECT_NEAR(moving->v2_v(), settled->v2_v(), 1e-9) << dt;
    }
    EXPECT_GT(std::abs(settled->analog_out_v() - before), 10 * kCountV) << "it moved";
  }
}

}  // namespace
