// The settling bound of the ADC samples (SYSTEM.md section 10, docs/timing.md): how far a
// sample taken a latch-to-sample window after the pair address changes can be from the
// receiver's settled value, at the fidelity in force. Two terms:
//   transient: the address step's swing times the step residual of a linear chain after the
//     window (envelope: tau3 = R3 C3 then IC4; circuit: also the phototransistor's slowest
//     pole at the weakest light it sits at, the high-pass, the amplifier pole and the loop
//     filter tau2 = R2 C2, in cascade);
//   steady: the largest deviation of the receiver model itself from its settled value once
//     the step is over (pulse ripple, lamp ripple, the settled value's own error), measured
//     on that model in periodic steady state over a grid of pulse photocurrents, plus the
//     grid's and the sampling's margins.
#pragma once

#include <string>
#include <vector>

#include "skinsim/core/sim_time.h"
#include "skinsim/hardware_models/hardware_params.h"
#include "skinsim/hardware_models/receiver_model.h"

namespace skinsim::scenario {
struct Scenario;
}

namespace skinsim::scheduler::timing {

// The linear chain whose unit step bounds the address step's transient: first-order poles
// in cascade, then IC4 (order 1 or 2, Butterworth) at corner_hz.
struct SettlingChain {
  std::vector<double> taus_s;      // first-order poles, each with its name below
  std::vector<std::string> names;  // e.g. "tau3 = R3 C3"
  double corner_hz = 0;
  int order = 2;
};

// The envelope's chain (tau3, IC4) or the circuit's (front end, loop filter, tau3, IC4).
SettlingChain settling_chain(const hardware_models::ReceiverParams& rp,
                             hardware_models::Fidelity fidelity, double weakest_light_a);

// max over t >= t0 of |1 - s(t)| for the chain's unit step s (exact on a 0.1 us grid).
double chain_residual_after(const SettlingChain& chain, double t0_s);
// The first time after which |1 - s(t)| stays within `residual`.
double chain_settle_time_s(const SettlingChain& chain, double residual);

// Slowest time constant of the phototransistor and its load (the 2x2 Jacobian of the node
// equations at the DC operating point of photocurrent i_ph): slower in less light.
double phototransistor_slow_tau_s(const hardware_models::ReceiverParams& rp, double i_ph_a);

// The steady term of one receiver model: deviation from the settled value at each grid
// photocurrent, the worst with its margins.
struct SteadyDeviation {
  std::vector<double> pulse_a;       // grid: 0, then lock threshold x 2^(k/6)
  std::vector<double> deviation;     // counts, max |analog out - settled| over the window
  std::vector<double> peak_to_peak;  // counts, of analog out - settled over the window
  double worst = 0;                  // max over the grid
  double worst_pulse_a = 0;
  double grid_margin = 0;      // max over neighbours of |d_k+1 - d_k| / 2
  double sampling_margin = 0;  // (1 - cos(pi f dt)) x peak-to-peak, worst
  double bound = 0;            // worst + grid_margin + sampling_margin
  double window_s = 0, settle_s = 0, sample_step_s = 0;
};

// Runs the model at each pulse photocurrent of the grid up to top_a (the scenario's ambient
// and lamp ripple from `optics`): settle_s from its quiescent start, then samples every
// sample_step_s over one lamp-ripple period (or 20 VCO periods without ripple).
SteadyDeviation steady_deviation(const hardware_models::ReceiverModel& model,
                                 const hardware_models::OpticsParams& optics, double lsb_v,
                                 double lock_threshold_a, double top_a, double settle_s);

// One receiver model's bound for samples window_s after the address step, over pulse
// photocurrents up to top_a: the transient of its fidelity's chain plus its steady term.
struct ReceiverSettling {
  SettlingChain chain;
  double weakest_light_a = 0;   // dark current plus the lowest ambient (between pulses)
  double swing_counts = 0;      // largest step of analog out (before the clamp) in counts
  double residual = 0;          // chain residual after the window
  double transient_counts = 0;  // swing x residual
  SteadyDeviation steady;
  double bound_counts = 0;  // transient + steady.bound
};
ReceiverSettling receiver_settling(const hardware_models::ReceiverModel& model,
                                   const hardware_models::OpticsParams& optics, double lsb_v,
                                   double lock_threshold_a, double top_a, double window_s);

struct SettlingBound {
  std::string fidelity;         // the fidelity the bound is for
  SimTime window_min;           // shortest time from the address latch to a sample
  double swing_counts = 0;      // largest step of analog out (before the clamp) in counts
  double residual = 0;          // chain residual after the window
  double transient_counts = 0;  // swing x residual
  double steady_counts = 0;     // the worst module's SteadyDeviation::bound
  double bound_counts = 0;      // transient + steady: the analytic bound of |held - settled|
  SimTime settle_time;          // time for the transient to stay within N counts
  std::string derivation;
};

// The bound for the scenario at sc.sim.fidelity; `window_derivation` explains window_min.
// Compiles the scenario's hardware at that fidelity and runs every module's receiver model
// (on up to `threads` threads, one module each; the result does not depend on them).
SettlingBound settling_bound(const scenario::Scenario& sc, SimTime window_min,
                             const std::string& window_derivation, double counts, int threads = 1);

}  // namespace skinsim::scheduler::timing
