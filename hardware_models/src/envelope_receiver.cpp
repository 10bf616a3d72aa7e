// The `envelope` receiver: the cycle-averaged quadrature detector and loop filter driven
// by the settled rises the circuit calibration tabulated, followed by IC4's low-pass.
//
// Averaged model (exact for the linear blocks): e1 = v1 - v1_0 relaxes to its settled
// rise E(I_pulse, I_ambient) with tau3 = R3 C3; IC4 filters offset - gain e1; v2 relaxes
// to its settled rise with tau2 = R2 C2. The ambient ripple enters as the first harmonic
// of E (secant over +-ripple around the DC ambient). With piecewise-constant input plus a
// sinusoid the linear system is solved in closed form: x(t) = x_p(t) + e^{A(t-t0)}(x0 -
// x_p(t0)), the matrix exponential cached for the last step length.
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>
#include <utility>

#include "envelope_modal.h"
#include "skinsim/core/error.h"
#include "skinsim/hardware_models/envelope_model.h"
#include "skinsim/hardware_models/envelope_tables.h"
#include "skinsim/hardware_models/receiver_blocks.h"

namespace skinsim::hardware_models::envelope {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using CVec3 = Eigen::Vector3cd;

class EnvelopeReceiver final : public Receiver {
 public:
  EnvelopeReceiver(const ReceiverParams& p, const ModuleParams& m,
                   std::shared_ptr<const EnvelopeTables> tables)
      : p_(p), m_(m), tables_(std::move(tables)) {
    tau3_s_ = p.r3_ohm * p.c3_f;
    tau2_s_ = p.r2_ohm * p.c2_f;
    const double w = kTwoPi * p.out_corner_hz;
    // x = [e1, y, yd]; x' = A x + c + b E(t).
    a_.setZero();
    a_(0, 0) = -1.0 / tau3_s_;
    b_ = Vec3(1.0 / tau3_s_, 0.0, 0.0);
    if (p.out_order == 1) {
      a_(1, 0) = -w * p.out_gain;
      a_(1, 1) = -w;
      a_(2, 2) = -1.0;  // unused state, stays 0
      c_ = Vec3(0.0, w * p.out_offset_v, 0.0);
    } else {
      a_(1, 2) = 1.0;
      a_(2, 0) = -w * w * p.out_gain;
      a_(2, 1) = -w * w;
      a_(2, 2) = -std::numbers::sqrt2 * w;
      c_ = Vec3(0.0, 0.0, w * w * p.out_offset_v);
    }
    a_inv_ = a_.inverse();
    init_modal();
    x_ = Vec3(0.0, p.out_offset_v, 0.0);
    e2_ = 0.0;
    set_input(ReceiverInput{});
    x_ = particular(rotation(0.0));  // start settled in the initial input
    e2_ = target2(rotation(0.0));
  }

  // New input: settled rises at the DC ambient and the first harmonic of the ripple.
  std::unique_ptr<Receiver> clone() const override {
    return std::make_unique<EnvelopeReceiver>(*this);
  }

  void set_input(const ReceiverInput& in) override {
    in_ = in;
    const double amb = in.ambient_a, r = std::abs(in.ambient_ripple_a);
    const double lo = std::max(0.0, amb - r), hi = amb + r;
    // Beyond the tables' ambient grid the rises would be the edge's: a wrong result, not
    // a reading. compile_hardware sizes the grid for the scene's light, so this is a gap
    // in that sizing, reported as such.
    if (!tables_->ambient_grid_a.empty() && hi > tables_->ambient_grid_a.back() * (1 + 1e-9))
      throw NumericalError(
          "receiver envelope (module f0 " + std::to_string(m_.f0_hz) + " Hz)", t_s_,
          "ambient photocurrent " + std::to_string(hi * 1e6) + " uA beyond the envelope tables' " +
              std::to_string(tables_->ambient_grid_a.back() * 1e6) +
              " uA; run at sim.fidelity=circuit");
    // So would a pulse beyond its pulse grid (it reaches the module's light ceiling:
    // optics_bound.h).
    if (!tables_->pulse_grid_a.empty() &&
        in.pulse_photocurrent_a > tables_->pulse_grid_a.back() * (1 + 1e-9))
      throw NumericalError(
          "receiver envelope (module f0 " + std::to_string(m_.f0_hz) + " Hz)", t_s_,
          "pulse photocurrent " + std::to_string(in.pulse_photocurrent_a * 1e6) + " uA (" +
              std::to_string(in.pulse_photocurrent_a / tables_->lock_threshold_a) +
              " x lock) beyond the envelope tables' " +
              std::to_string(tables_->pulse_grid_a.back() * 1e6) + " uA (" +
              std::to_string(tables_->pulse_grid_a.back() / tables_->lock_threshold_a) +
              " x lock); run at sim.fidelity=circuit");
    const double ambients[3] = {amb, hi, lo};
    double e1[3], e2[3];
    tables_->rises_at_ambients(in.pulse_photocurrent_a, ambients, r > 0.0 ? 3 : 1, e1, e2);
    e_dc_ = e1[0];
    e2_dc_ = e2[0];
    e_ac_ = e2_ac_ = 0.0;
    omega_ = kTwoPi * in.ambient_ripple_hz;
    if (r > 0.0) {
      e_ac_ = (e1[1] - e1[2]) / (hi - lo) * in.ambient_ripple_a;
      e2_ac_ = (e2[1] - e2[2]) / (hi - lo) * in.ambient_ripple_a;
    }
    // Constant part and phasor of the particular solution.
    x_dc_ = -a_inv_ * (c_ + b_ * e_dc_);
    const std::complex<double> jw(0.0, omega_);
    if (omega_ != response_omega_) {  // (jw - A)^-1 b, kept for the last ripple frequency
      response_ = (jw * Eigen::Matrix3cd::Identity() - a_.cast<std::complex<double>>())
                      .partialPivLu()
                      .solve(b_.cast<std::complex<double>>());
      response_omega_ = omega_;
    }
    x_ac_ = response_ * e_ac_;
    x2_ac_ = e2_ac_ / (1.0 + jw * tau2_s_);
    settled_ = blocks::output_clamp_v(p_, p_.out_offset_v - p_.out_gain * e_dc_);
  }

  void advance_to(double t_s) override {
    if (!(t_s >= t_s_))
      throw NumericalError("receiver envelope", t_s_,
                           "advance_to a time in the past: " + std::to_string(t_s));
    const double h = t_s - t_s_;
    if (h == 0.0) return;
    // The ripple phase at the start is the one computed at the end of the last step. Without
    // a ripple term the particular solutions do not read it: it is not computed then.
    std::complex<double> rot0(1.0, 0.0), rot1(1.0, 0.0);
    if (e_ac_ != 0.0 || e2_ac_ != 0.0) {
      rot0 = (rot_t_ == t_s_ && rot_omega_ == omega_) ? rot_ : rotation(t_s_);
      rot1 = rotation(t_s);
      rot_t_ = t_s;
      rot_omega_ = omega_;
      rot_ = rot1;
    } else {
      rot_t_ = -1.0;  // rot_ is no longer rotation(t_s_)
    }
    const Vec3 from = x_ - particular(rot0), to = particular(rot1);
    const double from2 = e2_ - target2(rot0), to2 = target2(rot1);
    if (settled_exactly(from, to) && settled_exactly(from2, to2)) {
      // x_ = to + phi (+-0) and e2_ = to2 + decay2 (+-0) are to and to2 bit for bit (phi and
      // decay2 are finite for a stable A and h > 0; no component of to is -0): skip them.
      x_ = to;
      e2_ = to2;
    } else {
      const Propagator& g = propagator(h);
      x_ = to + g.phi * from;
      e2_ = to2 + g.decay2 * from2;
    }
    t_s_ = t_s;
    const double th = digital_threshold_v(p_);
    if (!digital_ && x_(0) > th) digital_ = true;
    if (digital_ && x_(0) < th * (1.0 - p_.digital_hysteresis)) digital_ = false;
  }

  double time_s() const override { return t_s_; }
  double analog_out_v() const override { return blocks::output_clamp_v(p_, x_(1)); }
  bool digital_out() const override { return digital_; }
  double vco_hz() const override { return blocks::vco_hz(p_, m_.f0_hz, v2_v()); }
  double v1_v() const override { return p_.v1_quiescent_v + x_(0); }
  double v2_v() const override { return p_.v2_quiescent_v + e2_; }
  double settled_analog_out_v() const override { return settled_; }

 private:
  // e^{A h} and e^{-h/tau2} for a step h, from a small cache (the co-simulation's steps
  // take few distinct lengths: dwells, conversion times, event gaps).
  struct Propagator {
    double h = -1.0;
    Mat3 phi;
    double decay2 = 1.0;
  };
  const Propagator& propagator(double h) {
    for (const Propagator& g : cache_)
      if (g.h == h) return g;
    Propagator& g = cache_[next_slot_];
    next_slot_ = (next_slot_ + 1) % cache_.size();
    g.h = h;
    if (modal_) {  // V e^{D h} V^-1: three exponentials instead of a Pade approximant
      const CVec3 e = detail::modal_exponentials(eig_, h);  // (eig_ * h).array().exp()
      g.phi = (v_ * e.asDiagonal() * v_inv_).real();
    } else {
      g.phi = (a_ * h).exp();
    }
    g.decay2 = std::exp(-h / tau2_s_);
    return g;
  }

  // A's eigendecomposition, used for e^{A h} when A is safely diagonalisable (distinct
  // eigenvalues, well-conditioned eigenvectors); otherwise e^{A h} by Eigen's Pade.
  // Both are exact to rounding; the modal form agrees with Pade to ~1e-13 (tested).
  void init_modal() {
    // Balanced first (yd is in V/s, the others in V): A_s = S A S^-1, S = diag(1, 1, 1/w).
    const double w = kTwoPi * p_.out_corner_hz;
    const Vec3 scale(1.0, 1.0, 1.0 / w);
    const Mat3 a_s = scale.asDiagonal() * a_ * scale.cwiseInverse().asDiagonal();
    Eigen::EigenSolver<Mat3> es(a_s);
    if (es.info() != Eigen::Success) return;
    eig_ = es.eigenvalues();
    const Eigen::Matrix3cd v_s = es.eigenvectors();
    const Eigen::Matrix3cd v_s_inv = v_s.inverse();
    const double cond = v_s.norm() * v_s_inv.norm();  // Frobenius condition number
    v_ = scale.cwiseInverse().cast<std::complex<double>>().asDiagonal() * v_s;
    v_inv_ = v_s_inv * scale.cast<std::complex<double>>().asDiagonal();
    modal_ = std::isfinite(cond) && cond < 1e4;
    stable_ = modal_ && (eig_.real().array() < 0.0).all() && v_.allFinite() && v_inv_.allFinite();
  }

  // True when a state that is exactly on its particular solution (`from` = state - particular
  // at the start, all zeros) stays exactly on it: to + phi * from == to bit for bit. That
  // needs a finite propagator (stable_: all eigenvalues in the open left half plane, so
  // |e^{lambda h}| <= 1) and no -0 in `to` (-0 + +0 would be +0).
  bool settled_exactly(const Vec3& from, const Vec3& to) const {
    if (!stable_) return false;
    for (int i = 0; i < 3; ++i)
      if (from(i) != 0.0 || (to(i) == 0.0 && std::signbit(to(i)))) return false;
    return true;
  }
  bool settled_exactly(double from, double to) const {
    return tau2_s_ > 0.0 && from == 0.0 && !(to == 0.0 && std::signbit(to));
  }

  // e^{j omega t}: the ripple's phase at t.
  std::complex<double> rotation(double t) const { return std::polar(1.0, omega_ * t); }
  // The periodic particular solution of the IC4 chain at ripple phase rot.
  Vec3 particular(std::complex<double> rot) const {
    if (e_ac_ == 0.0) return x_dc_;
    return x_dc_ + (x_ac_ * rot).imag();
  }
  // The periodic particular solution of the loop filter at ripple phase rot.
  double target2(std::complex<double> rot) const {
    if (e2_ac_ == 0.0) return e2_dc_;
    return e2_dc_ + (x2_ac_ * rot).imag();
  }

  ReceiverParams p_;
  ModuleParams m_;
  std::shared_ptr<const EnvelopeTables> tables_;
  ReceiverInput in_;
  double tau3_s_ = 0.0, tau2_s_ = 0.0, omega_ = 0.0;
  Mat3 a_, a_inv_;
  std::array<Propagator, 8> cache_;
  bool modal_ = false, stable_ = false;
  Eigen::Matrix3cd v_, v_inv_;
  CVec3 eig_;
  std::size_t next_slot_ = 0;
  CVec3 response_ = CVec3::Zero();
  double response_omega_ = -1.0;
  std::complex<double> rot_{1.0, 0.0};  // rotation(rot_t_) at frequency rot_omega_
  double rot_t_ = -1.0, rot_omega_ = -1.0;
  Vec3 b_, c_, x_, x_dc_;
  CVec3 x_ac_;
  std::complex<double> x2_ac_;
  double e_dc_ = 0.0, e_ac_ = 0.0, e2_dc_ = 0.0, e2_ac_ = 0.0, e2_ = 0.0;
  double t_s_ = 0.0, settled_ = 0.0;
  bool digital_ = false;
};

}  // namespace

std::unique_ptr<Receiver> make_envelope_receiver(const ReceiverParams& params,
                                                 const ModuleParams& module,
                                                 std::shared_ptr<const EnvelopeTables> tables) {
  validate_receiver_params(params, module);
  if (!tables) throw std::logic_error("make_envelope_receiver: no tables");
  return std::make_unique<EnvelopeReceiver>(params, module, std::move(tables));
}

double settled_analog_out_v(const EnvelopeTables& tables, const ReceiverParams& params,
                            double pulse_photocurrent_a, double ambient_a) {
  const double rise = tables.v1_rise(pulse_photocurrent_a, ambient_a);
  return blocks::output_clamp_v(params, params.out_offset_v - params.out_gain * rise);
}

}  // namespace skinsim::hardware_models::envelope
