// The settling bound's parts against independent references: the cascade's unit step
// against its closed form, the phototransistor's slow pole against the decay of its own node
// equations, the bound's dependence on the fidelity, and the judge flagging a held error
// above it.
#include <gtest/gtest.h>

#include <cmath>

#include "skinsim/hardware_models/receiver_blocks.h"
#include "skinsim/scenario/load.h"
#include "skinsim/scheduler/timing_analysis.h"
#include "skinsim/scheduler/timing_settling.h"
#include "skinsim/scheduler/timing_verify.h"

namespace skinsim::scheduler::timing {
namespace {

namespace hw = skinsim::hardware_models;

TEST(SettlingBound, TwoPolesMatchTheClosedForm) {
  // IC4 of order 1 far above both poles: the chain is two first-order poles in cascade.
  SettlingChain c;
  c.taus_s = {30e-6, 120e-6};
  c.names = {"a", "b"};
  c.corner_hz = 1e8;
  c.order = 1;
  for (double t : {100e-6, 400e-6, 1000e-6}) {
    const double ta = c.taus_s[0], tb = c.taus_s[1];
    // Residual of 1/((1 + s ta)(1 + s tb)): (tb e^{-t/tb} - ta e^{-t/ta}) / (tb - ta),
    // decreasing in t, so the max over t' >= t is at t.
    const double closed = (tb * std::exp(-t / tb) - ta * std::exp(-t / ta)) / (tb - ta);
    EXPECT_NEAR(chain_residual_after(c, t) / closed, 1.0, 2e-3) << t;
  }
  // Settling to the residual at 400 us takes 400 us (within the 0.1 us grid and IC4's lag).
  const double r400 = (120e-6 * std::exp(-400.0 / 120) - 30e-6 * std::exp(-400.0 / 30)) / 90e-6;
  EXPECT_NEAR(chain_settle_time_s(c, r400), 400e-6, 0.5e-6);
}

// Integrates the node equations from a small offset of the DC point (RK4, 0.1 ns) and
// returns the decay time constant of the emitter's deviation late in the transient.
double measured_slow_tau_s(const hw::ReceiverParams& p, double i_ph) {
  const auto dc = hw::blocks::phototransistor_dc(p, i_ph);
  double vb = dc.vb + 1e-3, ve = dc.ve;
  const double h = 1e-10;
  const double t1 = 4 * phototransistor_slow_tau_s(p, i_ph), t2 = 2 * t1;
  double d1 = 0;
  for (double t = 0; t < t2; t += h) {
    if (d1 == 0 && t >= t1) d1 = std::abs(ve - dc.ve);
    auto f = [&](double b, double e, double& db, double& de) {
      hw::blocks::phototransistor_rates(p, b, e, i_ph, db, de);
    };
    double k1b, k1e, k2b, k2e, k3b, k3e, k4b, k4e;
    f(vb, ve, k1b, k1e);
    f(vb + h / 2 * k1b, ve + h / 2 * k1e, k2b, k2e);
    f(vb + h / 2 * k2b, ve + h / 2 * k2e, k3b, k3e);
    f(vb + h * k3b, ve + h * k3e, k4b, k4e);
    vb += h / 6 * (k1b + 2 * k2b + 2 * k3b + k4b);
    ve += h / 6 * (k1e + 2 * k2e + 2 * k3e + k4e);
  }
  return (t2 - t1) / std::log(d1 / std::abs(ve - dc.ve));
}

TEST(SettlingBound, PhototransistorSlowPoleMatchesItsDecay) {
  const hw::ReceiverParams p;
  const double bright = phototransistor_slow_tau_s(p, 2e-6),
               dim = phototransistor_slow_tau_s(p, 0.1e-6);
  EXPECT_NEAR(measured_slow_tau_s(p, 2e-6) / bright, 1.0, 0.02);
  EXPECT_NEAR(measured_slow_tau_s(p, 0.1e-6) / dim, 1.0, 0.02);
  EXPECT_GT(dim, 1.5 * bright);  // slower in less light (SYSTEM.md section 5)
}

TEST(SettlingBound, DependsOnTheFidelity) {
  auto sc = scenario::load_scenario_or_throw(std::string(SKINSIM_SOURCE_DIR) +
                                             "/scenarios/faults/motion.yaml");
  const SimTime window = SimTime::us(1252);
  const SettlingBound env = settling_bound(sc, window, "w", 2.0, 2);
  sc.sim.fidelity = hw::Fidelity::kCircuit;
  const SettlingBound cir = settling_bound(sc, window, "w", 2.0, 2);
  EXPECT_EQ(env.fidelity, "envelope");
  EXPECT_EQ(cir.fidelity, "circuit");
  EXPECT_NE(cir.derivation.find("loop filter tau2"), std::string::npos);
  EXPECT_EQ(env.derivation.find("loop filter tau2"), std::string::npos);
  // The circuit's chain has the front end and the loop filter before tau3: slower.
  EXPECT_GT(cir.residual, env.residual);
  // The circuit's ripple (lamp and pulses) and its distance from the tabulated settled
  // value are larger than the envelope's first-harmonic lamp ripple.
  EXPECT_GT(cir.steady_counts, 5 * env.steady_counts);
  EXPECT_DOUBLE_EQ(cir.bound_counts, cir.transient_counts + cir.steady_counts);
  EXPECT_DOUBLE_EQ(env.bound_counts, env.transient_counts + env.steady_counts);
}

TEST(TimingJudge, SettlingAboveItsBoundIsAnAnalysisError) {
  const auto sc = scenario::load_scenario_or_throw(std::string(SKINSIM_SOURCE_DIR) +
                                                   "/scenarios/faults/motion.yaml");
  const TimingModel m = scenario_timing_model(sc);
  const TimingAnalysis a = analyze_timing(sc, m);
  double bound = -1;
  for (const auto& c : a.constraints)
    if (c.constraint.kind == ConstraintKind::kSettling) bound = c.analytic;
  ASSERT_GT(bound, 0);
  RunOutcome run;
  run.ok = true;
  run.measured.settling_on_held_reference = true;
  run.measured.settling_error.count = 10;
  auto settling = [&](const std::vector<ConstraintVerdict>& v) {
    for (const auto& c : v)
      if (c.analysis.constraint.kind == ConstraintKind::kSettling) return c;
    return ConstraintVerdict{};
  };
  run.measured.settling_error.worst = bound * 1.01;  // above the bound, below the 2 counts
  ConstraintVerdict v = settling(judge(m, a, {run}));
  EXPECT_TRUE(v.pass);
  EXPECT_TRUE(v.analysis_error);
  run.measured.settling_error.worst = bound * 0.99;
  v = settling(judge(m, a, {run}));
  EXPECT_TRUE(v.pass);
  EXPECT_FALSE(v.analysis_error);
  run.measured.settling_error.worst = 2.5;  // above the limit too
  v = settling(judge(m, a, {run}));
  EXPECT_FALSE(v.pass);
  EXPECT_TRUE(v.analysis_error);
}

}  // namespace
}  // namespace skinsim::scheduler::timing
