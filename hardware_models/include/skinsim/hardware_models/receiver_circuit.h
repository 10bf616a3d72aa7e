// The `circuit` fidelity: one module's receive chain as an ODE system integrated by CVODE.
//
// The model is SYSTEM.md section 5 unchanged; only its integration is split by where the
// right-hand side jumps. CVODE integrates the blocks whose equations never see the VCO
// reference signs: base and emitter voltage of the phototransistor, high-pass capacitor,
// amplifier output, and six sign-free linear "carrier" states driven by the limiter
// output v_in: U1, U2 (the pin-1 / pin-2 filters fed by gm v_in without the reference
// sign), their integrals P1, P2, and IC4's low-pass driven by U1 (Yu, Yud). Within a
// quarter cycle the reference signs r_O, r_L are constants, so by linearity the true
// detector rises e1 = v1 - v1_0, e2 = v2 - v2_0, their integrals, IC4's output and the
// VCO phase are exact closed forms of the carrier states and of their values at the
// segment start (exponentials of the filter time constants, IC4's homogeneous solution).
// Quarter-cycle boundaries (phi = k/4) and the VCO clamp limits are edges checked on
// those closed forms at every CVODE step end and located inside the step on CVODE's dense
// output (compiled code instead of CVODE's unoptimised root finder); they start a new segment but
// need no restart, since nothing CVODE integrates changes there. Only light edges restart CVODE:
// the one-shot (fired by a rising VCO edge, ended by a scheduled stop), foreign-pulse edges and
// input changes, and each only where it changes the photocurrent (a dark module's LED edges do
// not). BDF with the analytic Jacobian.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "skinsim/hardware_models/receiver.h"
#include "skinsim/numerics/cvode.h"

namespace skinsim::hardware_models {

namespace envelope {
struct EnvelopeTables;
}
namespace detail {
class CircuitStepper;
}

class CircuitReceiver final : public Receiver {
 public:
  // The states CVODE integrates (see the file comment).
  enum Index : std::size_t { kVb, kVe, kHpC, kVa, kU1, kU2, kP1, kP2, kYu, kYud, kSize };
  static const std::array<const char*, kSize>& state_names();
  static const char* block_of(std::size_t index);

  // Starts at t = 0 in the DC operating point of `input` with the LED off. `tables` (those
  // of params and module) give settled_analog_out_v; without them they are loaded on its
  // first call (envelope::load_tables).
  CircuitReceiver(const ReceiverParams& params, const ModuleParams& module,
                  const ReceiverInput& input = {},
                  std::shared_ptr<const envelope::EnvelopeTables> tables = nullptr);
  ~CircuitReceiver() override;
  // A copy in the present state with a fresh integrator (continues within tolerance).
  std::unique_ptr<Receiver> clone() const override;

  void set_input(const ReceiverInput& input) override;
  // Starts a new segment at time_s() with the new rate (the phase is continuous).
  void set_vco_offset_hz(double offset_hz) override;
  void advance_to(double t_s) override;
  double time_s() const override { return t_s_; }
  double analog_out_v() const override;
  bool digital_out() const override { return digital_; }
  double vco_hz() const override;
  double v1_v() const override { return params_.v1_quiescent_v + now_.e1; }
  double v2_v() const override { return params_.v2_quiescent_v + now_.e2; }
  double settled_analog_out_v() const override;

  const ReceiverParams& params() const { return params_; }
  std::span<const double> state() const;  // the CVODE states (Index)
  double limiter_out_v() const;           // v_in, the PLL's input
  bool led_on() const { return led_on_; }
  long pulses_fired() const { return pulses_; }
  // When the one-shot last fired (-1 before the first pulse).
  double last_pulse_start_s() const {
    return pulses_ > 0 ? led_off_s_ - params_.pulse_width_s : -1.0;
  }
  // The earliest instant the one-shot can fire next, from the phase now and the VCO's
  // fastest rate f0 (1 + vco_clamp); never before time_s() + 1 ns (the co-simulation's
  // lockstep of modules lighting each other, docs/interference.md).
  double earliest_next_fire_s() const;
  // With the log on, every firing time of the one-shot is appended to pulse_log() (the
  // light this module's LED sends to other modules; a pulse lit when the log is turned on
  // is its first entry); forget_pulses_before(t) drops those that ended before t.
  void set_pulse_log(bool on);
  const std::vector<double>& pulse_log() const { return pulse_log_; }
  void forget_pulses_before(double t_s);
  // Summed over all restarts; root_evals counts the edge-function evaluations (edges()).
  numerics::CvodeStats stats() const;
  long restarts() const { return restarts_; }
  // Integrals of v1 - v1_0 and v2 - v2_0 over [0, time_s()] (V s), for exact averages.
  double v1_rise_integral_vs() const { return now_.q1; }
  double v2_rise_integral_vs() const { return now_.q2; }
  // VCO phase counted from t = 0 (cycles).
  double phase_cycles() const {
    return static_cast<double>(quadrant_ - local_quadrant()) / 4.0 + now_.phi;
  }

  // The sign-dependent part of the model at one instant: VCO phase within the cycle,
  // detector rises, their integrals and IC4's two states.
  struct Detectors {
    double phi = 0.0, e1 = 0.0, e2 = 0.0, q1 = 0.0, q2 = 0.0, y = 0.0, yd = 0.0;
  };

 private:
  class System;
  // A stretch with constant reference signs and VCO clamp mode: the detector values and
  // the carrier states at its start.
  struct Segment {
    double t0 = 0.0;
    Detectors at0;
    double u1 = 0.0, u2 = 0.0, p1 = 0.0, p2 = 0.0, yu = 0.0, yud = 0.0;
    double r_loop = 1.0, r_out = 1.0;
    int clamp = 0;  // 0 free, +1 at 1 + vco_clamp, -1 at 1 - vco_clamp
  };
  // The three edge functions (see edges()) and a stop found by next_event().
  struct Edges {
    std::array<double, 3> g{};
  };
  struct Event {
    bool root = false;
    std::array<int, 3> directions{};  // +1 rising, -1 falling, 0 no crossing
  };
  CircuitReceiver(const CircuitReceiver& other);  // for clone()
  numerics::CvodeOptions cvode_options() const;
  // The integrator params_.circuit_solver names, started at (t, y).
  std::unique_ptr<detail::CircuitStepper> make_stepper(double t, std::span<const double> y);
  Detectors detectors_at(double t, std::span<const double> y) const;
  Edges edges(double t, std::span<const double> y) const;
  Event next_event(double t_stop);
  void locate_edge(double t_hi, Edges g_hi, Event& ev);
  double phi_at(double t, std::span<const double> y) const;
  void begin_segment(const Detectors& d);
  void restart();
  void fire_one_shot();
  void update_digital();
  [[noreturn]] void rethrow_named(const std::exception& e, double t) const;
  double total_photocurrent_a(double t) const;
  double next_foreign_edge_s(double after_s) const;
  // The switched part of the photocurrent: own LED pulse (while lit) plus foreign light.
  double switched_light_a() const;

  ReceiverParams params_;
  ModuleParams module_;
  ReceiverInput input_;
  std::unique_ptr<System> system_;
  std::unique_ptr<detail::CircuitStepper> stepper_;
  double t_s_ = 0.0;
  std::array<double, kSize> y_{};  // the CVODE states at t_s_ (CVODE itself may be ahead)
  Edges edges_lo_;                 // edges(t_s_, y_) when edges_valid_
  bool edges_valid_ = false;
  mutable long edge_evals_ = 0;
  long quadrant_ = 0;  // floor(4 phi) of the current segment (phi counted from t = 0)
  long local_quadrant() const { return ((quadrant_ % 4) + 4) % 4; }
  Segment seg_;
  Detectors now_;                       // at t_s_
  double tau1_s_ = 0.0, tau2_s_ = 0.0;  // R3 C3, R2 C2
  bool led_on_ = false;
  double led_off_s_ = 0.0;
  double foreign_a_ = 0.0;  // foreign photocurrent in the current segment
  bool digital_ = false;
  long pulses_ = 0;
  double f0_hz_ = 0.0;  // the VCO's free-running rate now (module f0 + offset)
  bool log_pulses_ = false;
  std::vector<double> pulse_log_;
  mutable std::optional<double> settled_cache_;
  mutable std::shared_ptr<const envelope::EnvelopeTables> tables_;  // this receiver's own
  numerics::CvodeStats stats_done_;
  long restarts_ = 0;
  friend class System;
};

}  // namespace skinsim::hardware_models
