// The `circuit` receiver: block equations of SYSTEM.md section 5 integrated by CVODE, with
// every VCO quarter-cycle edge and clamp limit found as a root and every pulse end and
// foreign-light edge scheduled. The sign-dependent detectors are closed forms of
// sign-free carrier states (receiver_circuit.h), so only light edges restart CVODE.
#include "skinsim/hardware_models/receiver_circuit.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <utility>

#include "circuit_stepper.h"
#include "skinsim/core/error.h"
#include "skinsim/hardware_models/envelope_model.h"
#include "skinsim/hardware_models/envelope_tables.h"
#include "skinsim/hardware_models/receiver_blocks.h"

namespace skinsim::hardware_models {
namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Most CVODE steps between two stops (edges, light edges, requested times) before the
// integration counts as stuck (CVODE's CV_TOO_MUCH_WORK for one CVode call before).
constexpr long kMaxStepsPerStop = 20000;
// The Rosenbrock integrator's first step after a restart (light edges are where the
// front end's fast transients start).
constexpr double kRosenbrockInitStepS = 1e-7;
constexpr double kRosenbrockTolScale = 10.0;

// -(exp(-x) - 1) = 1 - exp(-x), accurate for small x.
double one_minus_exp(double x) { return -std::expm1(-x); }

// IC4's free response (zeta = 1/sqrt2) after dt from value y0 and slope v0.
void ic4_homogeneous(double w, double y0, double v0, double dt, double& y, double& v) {
  const double sigma = -w / std::numbers::sqrt2, wd = w / std::numbers::sqrt2;
  const double e = std::exp(sigma * dt), c = std::cos(wd * dt), s = std::sin(wd * dt);
  y = e * (y0 * c + (v0 - sigma * y0) / wd * s);
  v = e * (v0 * c + (sigma * v0 - (sigma * sigma + wd * wd) * y0) / wd * s);
}

// (exp(a dt) - 1) / a, and dt at a = 0.
double expm1_over(double a, double dt) {
  const double x = a * dt;
  if (std::abs(x) < 1e-12) return dt * (1.0 + 0.5 * x);
  return std::expm1(x) / a;
}

}  // namespace

// The ODE right-hand side and its Jacobian (nothing here depends on the reference signs).
// The edge functions are not CVODE roots: the receiver checks them itself at every step
// end (edges()) and locates crossings on CVODE's dense output (next_event()).
class CircuitReceiver::System final : public numerics::OdeSystem,
                                      public numerics::RosenbrockSystem {
 public:
  explicit System(const CircuitReceiver& owner) : r_(owner), k_(quotients(owner.params_)) {}
  std::size_t size() const override { return kSize; }
  bool has_jacobian() const override { return true; }

  // dy/dt of the CVODE states.
  void rhs(double t, std::span<const double> y, std::span<double> ydot) override {
    if (anchored_) return rhs_rosenbrock(t, y, ydot);
    const ReceiverParams& p = r_.params_;
    const double i_ph = r_.total_photocurrent_a(t);
    blocks::phototransistor_rates(p, y[kVb], y[kVe], i_ph, ydot[kVb], ydot[kVe]);
    const double v_hp = y[kVe] - y[kHpC];
    ydot[kHpC] = v_hp * kTwoPi * p.highpass_hz;
    ydot[kVa] = (blocks::amplifier_target_v(p, v_hp) - y[kVa]) * kTwoPi * p.amp_pole_hz;
    const double v_in = blocks::limiter_v(p, y[kVa]);
    ydot[kU1] = (p.gm_a_v * v_in - y[kU1] / p.r3_ohm) / p.c3_f;
    ydot[kU2] = (p.gm_a_v * v_in - y[kU2] / p.r2_ohm) / p.c2_f;
    ydot[kP1] = y[kU1];
    ydot[kP2] = y[kU2];
    const double w = kTwoPi * p.out_corner_hz;
    const double u = -p.out_gain * y[kU1];
    if (p.out_order == 1) {
      ydot[kYu] = w * (u - y[kYu]);
      ydot[kYud] = 0.0;
    } else {
      ydot[kYu] = y[kYud];
      ydot[kYud] = w * w * (u - y[kYu]) - std::numbers::sqrt2 * w * y[kYud];
    }
  }

  // Analytic Jacobian of rhs (column-major, jac[j * kSize + i] = d f_i / d y_j).
  bool jacobian(double, std::span<const double> y, std::span<double> jac) override {
    const ReceiverParams& p = r_.params_;
    auto J = [&](std::size_t i, std::size_t j) -> double& { return jac[j * kSize + i]; };
    // Phototransistor: Ebers-Moll conductances of the forward and reverse diodes.
    const double vt = p.thermal_voltage_v;
    const double xf = (y[kVb] - y[kVe]) / vt, xr = (y[kVb] - p.vcc_v) / vt;
    const double gf = p.is_a / vt * std::exp(std::min(xf, 40.0));
    const double gr = p.is_a / vt * std::exp(std::min(xr, 40.0));
    const double dic_dvb = gf - gr * (1.0 + 1.0 / p.beta_r), dic_dve = -gf;
    const double die_dvb = gf * (1.0 + 1.0 / p.beta_f) - gr, die_dve = -gf * (1.0 + 1.0 / p.beta_f);
    const double gl = 1.0 / p.load_ohm;
    J(kVb, kVb) = dic_dvb / p.cjc_f;
    J(kVb, kVe) = (dic_dve - gl) / p.cjc_f;
    const double dbe_dvb = -die_dvb / p.cje_f, dbe_dve = (gl - die_dve) / p.cje_f;
    J(kVe, kVb) = J(kVb, kVb) - dbe_dvb;
    J(kVe, kVe) = J(kVb, kVe) - dbe_dve;
    // High-pass and amplifier.
    const double whp = kTwoPi * p.highpass_hz, wa = kTwoPi * p.amp_pole_hz;
    J(kHpC, kVe) = whp;
    J(kHpC, kHpC) = -whp;
    const double th = std::tanh(p.amp_gain * (y[kVe] - y[kHpC]) / p.amp_rail_v);
    const double ga = p.amp_gain * (1.0 - th * th);
    J(kVa, kVe) = ga * wa;
    J(kVa, kHpC) = -ga * wa;
    J(kVa, kVa) = -wa;
    // Carriers through the limiter's slope.
    const double tl = std::tanh(y[kVa] / p.limiter_v);
    const double dvin = p.gm_a_v * (1.0 - tl * tl);
    J(kU1, kVa) = dvin / p.c3_f;
    J(kU1, kU1) = -1.0 / (p.r3_ohm * p.c3_f);
    J(kU2, kVa) = dvin / p.c2_f;
    J(kU2, kU2) = -1.0 / (p.r2_ohm * p.c2_f);
    J(kP1, kU1) = 1.0;
    J(kP2, kU2) = 1.0;
    const double w = kTwoPi * p.out_corner_hz;
    if (p.out_order == 1) {
      J(kYu, kU1) = -w * p.out_gain;
      J(kYu, kYu) = -w;
    } else {
      J(kYu, kYud) = 1.0;
      J(kYud, kU1) = -w * w * p.out_gain;
      J(kYud, kYu) = -w * w;
      J(kYud, kYud) = -std::numbers::sqrt2 * w;
    }
    return true;
  }

  // Rosenbrock: the same Jacobian kept as its nonzeros. It is block lower triangular in
  // the state order (vb, ve) | hp | va | u1 | u2 | p1 | p2 | (yu, yud), so a solve with
  // shift*I - J is a 2x2 solve, forward substitution and another 2x2 solve.
  // Also anchors the ripple's phase at t: the step's right-hand sides (all within one
  // step of t) take sin(w t') by the angle-addition formula with Taylor series of the
  // small offset, instead of calling sin each time.
  void set_jacobian(double t, std::span<const double> y) override {
    jac_.fill(0.0);
    jacobian(t, y, jac_);
    const ReceiverInput& in = r_.input_;
    anchored_ = true;
    anchor_t_ = t;
    ripple_w_ = kTwoPi * in.ambient_ripple_hz;
    anchor_sin_ = std::sin(ripple_w_ * t);
    anchor_cos_ = std::cos(ripple_w_ * t);
  }
  bool time_derivative(double, std::span<const double>, std::span<double> ft) override {
    const ReceiverParams& p = r_.params_;
    const ReceiverInput& in = r_.input_;
    if (in.ambient_ripple_a == 0.0 || in.ambient_ripple_hz == 0.0) return false;
    const double di = in.ambient_ripple_a * ripple_w_ * anchor_cos_;  // d i_ph / dt
    std::fill(ft.begin(), ft.end(), 0.0);
    ft[kVb] = di / p.cjc_f;
    ft[kVe] = di / p.cjc_f;
    return true;
  }
  void factor(double shift) override {
    shift_ = shift;
    const double a = shift - J(kVb, kVb), b = -J(kVb, kVe), c = -J(kVe, kVb),
                 d = shift - J(kVe, kVe);
    const double det = a * d - b * c;
    inv1_ = {d / det, -b / det, -c / det, a / det};
    d_hp_ = 1.0 / (shift - J(kHpC, kHpC));
    d_va_ = 1.0 / (shift - J(kVa, kVa));
    d_u1_ = 1.0 / (shift - J(kU1, kU1));
    d_u2_ = 1.0 / (shift - J(kU2, kU2));
    const double e = shift - J(kYu, kYu), f = -J(kYu, kYud), g = -J(kYud, kYu),
                 h = shift - J(kYud, kYud);
    const double det2 = e * h - f * g;
    inv2_ = {h / det2, -f / det2, -g / det2, e / det2};
  }
  void solve(std::span<double> x) const override {
    const double b0 = x[kVb], b1 = x[kVe];
    x[kVb] = inv1_[0] * b0 + inv1_[1] * b1;
    x[kVe] = inv1_[2] * b0 + inv1_[3] * b1;
    x[kHpC] = (x[kHpC] + J(kHpC, kVe) * x[kVe]) * d_hp_;
    x[kVa] = (x[kVa] + J(kVa, kVe) * x[kVe] + J(kVa, kHpC) * x[kHpC]) * d_va_;
    x[kU1] = (x[kU1] + J(kU1, kVa) * x[kVa]) * d_u1_;
    x[kU2] = (x[kU2] + J(kU2, kVa) * x[kVa]) * d_u2_;
    x[kP1] = (x[kP1] + x[kU1]) / shift_;
    x[kP2] = (x[kP2] + x[kU2]) / shift_;
    const double c0 = x[kYu] + J(kYu, kU1) * x[kU1], c1 = x[kYud] + J(kYud, kU1) * x[kU1];
    x[kYu] = inv2_[0] * c0 + inv2_[1] * c1;
    x[kYud] = inv2_[2] * c0 + inv2_[3] * c1;
  }

 private:
  double J(std::size_t i, std::size_t j) const { return jac_[j * kSize + i]; }

  // The same equations as rhs with the parameter quotients precomputed and exp(x) - 1 for
  // the forward junction (x > 1 there: as accurate as expm1, and cheaper). Rounds
  // differently from rhs, so only the Rosenbrock integrator uses it (CVODE keeps rhs).
  // tanh through one exp: glibc's tanh goes through expm1, twice the cost (29 % of a circuit
  // run). Absolute error a few ulps of 1, which is what the rails and the limiter multiply;
  // exactly +-1 beyond |x| = 20 (tanh is 1 in double from 19.1).
  static double tanh_by_exp(double x) {
    if (x > 20.0) return 1.0;
    if (x < -20.0) return -1.0;
    return 1.0 - 2.0 / (std::exp(2.0 * x) + 1.0);
  }
  void rhs_rosenbrock(double t, std::span<const double> y, std::span<double> ydot) const {
    const ReceiverParams& p = r_.params_;
    const double i_ph = anchored_photocurrent_a(t);
    const double xf = (y[kVb] - y[kVe]) * k_.inv_vt, xr = (y[kVb] - p.vcc_v) * k_.inv_vt;
    const double em_f = xf > 1.0 && xf <= 40.0 ? std::exp(xf) - 1.0 : blocks::limited_expm1(xf);
    const double i_f = p.is_a * em_f, i_r = p.is_a * blocks::limited_expm1(xr);
    const double ic = i_f - i_r * k_.rev_ic;
    const double ie = ic + i_f * k_.inv_bf + i_r * k_.inv_br;
    const double i_load = y[kVe] * k_.inv_rl;
    const double dvb = (i_ph + ic - i_load) * k_.inv_cjc;
    ydot[kVb] = dvb;
    ydot[kVe] = dvb - (i_load - ie) * k_.inv_cje;
    const double v_hp = y[kVe] - y[kHpC];
    ydot[kHpC] = v_hp * k_.whp;
    ydot[kVa] = (p.amp_rail_v * tanh_by_exp(v_hp * k_.amp_k) - y[kVa]) * k_.wa;
    const double v_in = p.limiter_v * tanh_by_exp(y[kVa] * k_.inv_lim);
    ydot[kU1] = k_.gm_c3 * v_in - y[kU1] * k_.inv_tau1;
    ydot[kU2] = k_.gm_c2 * v_in - y[kU2] * k_.inv_tau2;
    ydot[kP1] = y[kU1];
    ydot[kP2] = y[kU2];
    const double u = -p.out_gain * y[kU1];
    if (p.out_order == 1) {
      ydot[kYu] = k_.w * (u - y[kYu]);
      ydot[kYud] = 0.0;
    } else {
      ydot[kYu] = y[kYud];
      ydot[kYud] = k_.w2 * (u - y[kYu]) - k_.sqrt2_w * y[kYud];
    }
  }
  struct Quotients {
    double inv_vt, rev_ic, inv_bf, inv_br, inv_rl, inv_cjc, inv_cje, whp, amp_k, wa, inv_lim, gm_c3,
        gm_c2, inv_tau1, inv_tau2, w, w2, sqrt2_w;
  };
  static Quotients quotients(const ReceiverParams& p) {
    Quotients q{};
    q.inv_vt = 1.0 / p.thermal_voltage_v;
    q.rev_ic = 1.0 + 1.0 / p.beta_r;
    q.inv_bf = 1.0 / p.beta_f;
    q.inv_br = 1.0 / p.beta_r;
    q.inv_rl = 1.0 / p.load_ohm;
    q.inv_cjc = 1.0 / p.cjc_f;
    q.inv_cje = 1.0 / p.cje_f;
    q.whp = kTwoPi * p.highpass_hz;
    q.amp_k = p.amp_gain / p.amp_rail_v;
    q.wa = kTwoPi * p.amp_pole_hz;
    q.inv_lim = 1.0 / p.limiter_v;
    q.gm_c3 = p.gm_a_v / p.c3_f;
    q.gm_c2 = p.gm_a_v / p.c2_f;
    q.inv_tau1 = 1.0 / (p.r3_ohm * p.c3_f);
    q.inv_tau2 = 1.0 / (p.r2_ohm * p.c2_f);
    q.w = kTwoPi * p.out_corner_hz;
    q.w2 = q.w * q.w;
    q.sqrt2_w = std::numbers::sqrt2 * q.w;
    return q;
  }
  // total_photocurrent_a(t) with the ripple from the anchor of set_jacobian.
  double anchored_photocurrent_a(double t) const {
    const ReceiverInput& in = r_.input_;
    const double x = ripple_w_ * (t - anchor_t_);
    double ripple = 0.0;
    if (std::abs(x) < 0.05) {  // Taylor terms beyond x^6 are below 1e-16
      const double x2 = x * x;
      const double c = 1.0 - x2 * (0.5 - x2 * (1.0 / 24.0 - x2 / 720.0));
      const double s = x * (1.0 - x2 * (1.0 / 6.0 - x2 * (1.0 / 120.0 - x2 / 5040.0)));
      ripple = anchor_sin_ * c + anchor_cos_ * s;
    } else {
      ripple = std::sin(ripple_w_ * t);
    }
    double i =
        r_.params_.dark_current_a + in.ambient_a + in.ambient_ripple_a * ripple + r_.foreign_a_;
    if (r_.led_on_) i += in.pulse_photocurrent_a;
    return i;
  }
  const CircuitReceiver& r_;
  Quotients k_;
  bool anchored_ = false;  // only the Rosenbrock integrator sets the anchor
  double anchor_t_ = 0.0, ripple_w_ = 0.0, anchor_sin_ = 0.0, anchor_cos_ = 1.0;
  std::array<double, kSize * kSize> jac_{};
  double shift_ = 1.0, d_hp_ = 0.0, d_va_ = 0.0, d_u1_ = 0.0, d_u2_ = 0.0;
  std::array<double, 4> inv1_{}, inv2_{};
};

// g0: the VCO phase reaches the next quarter-cycle boundary; g1, g2: the VCO's relative
// frequency deviation k_v e2 reaches +-vco_clamp.
CircuitReceiver::Edges CircuitReceiver::edges(double t, std::span<const double> y) const {
  ++edge_evals_;
  const double dt = t - seg_.t0;
  const double c2 = seg_.at0.e2 - seg_.r_loop * seg_.u2;
  const double em1 = std::expm1(-dt / tau2_s_);  // exp(-dt/tau2) - 1
  const double e2 = seg_.r_loop * y[kU2] + c2 * (1.0 + em1);
  double phi = 0.0;
  if (seg_.clamp != 0) {
    phi = seg_.at0.phi + f0_hz_ * (1.0 + seg_.clamp * params_.vco_clamp) * dt;
  } else {
    const double i2 = seg_.r_loop * (y[kP2] - seg_.p2) - c2 * tau2_s_ * em1;
    phi = seg_.at0.phi + f0_hz_ * (dt + params_.kv_per_v * i2);
  }
  const double dev = params_.kv_per_v * e2;
  return {phi - static_cast<double>(local_quadrant() + 1) / 4.0, dev - params_.vco_clamp,
          dev + params_.vco_clamp};
}

double CircuitReceiver::phi_at(double t, std::span<const double> y) const {
  const double dt = t - seg_.t0;
  if (seg_.clamp != 0) return seg_.at0.phi + f0_hz_ * (1.0 + seg_.clamp * params_.vco_clamp) * dt;
  const double c2 = seg_.at0.e2 - seg_.r_loop * seg_.u2;
  const double i2 = seg_.r_loop * (y[kP2] - seg_.p2) + c2 * tau2_s_ * one_minus_exp(dt / tau2_s_);
  return seg_.at0.phi + f0_hz_ * (dt + params_.kv_per_v * i2);
}

CircuitReceiver::Detectors CircuitReceiver::detectors_at(double t,
                                                         std::span<const double> y) const {
  const ReceiverParams& p = params_;
  const double dt = t - seg_.t0;
  const double ro = seg_.r_out, rl = seg_.r_loop;
  const double c1 = seg_.at0.e1 - ro * seg_.u1, c2 = seg_.at0.e2 - rl * seg_.u2;
  const double ex1 = std::exp(-dt / tau1_s_), ex2 = std::exp(-dt / tau2_s_);
  Detectors d;
  d.e1 = ro * y[kU1] + c1 * ex1;
  d.e2 = rl * y[kU2] + c2 * ex2;
  d.q1 = seg_.at0.q1 + ro * (y[kP1] - seg_.p1) + c1 * tau1_s_ * one_minus_exp(dt / tau1_s_);
  d.q2 = seg_.at0.q2 + rl * (y[kP2] - seg_.p2) + c2 * tau2_s_ * one_minus_exp(dt / tau2_s_);
  d.phi = phi_at(t, y);
  // IC4: offset response + the carrier's response + the response to c1 exp(-t/tau1),
  // plus the free response that matches the state at the segment start.
  const double w = kTwoPi * p.out_corner_hz, off = p.out_offset_v;
  if (p.out_order == 1) {
    const double ew = std::exp(-w * dt);
    d.y = off + ro * y[kYu] + ew * (seg_.at0.y - off - ro * seg_.yu) -
          p.out_gain * w * c1 * ew * expm1_over(w - 1.0 / tau1_s_, dt);
    d.yd = 0.0;
  } else {
    const double a = 1.0 / tau1_s_;
    const double k = -p.out_gain * w * w * c1 / (a * a - std::numbers::sqrt2 * w * a + w * w);
    double hy = 0.0, hv = 0.0;
    ic4_homogeneous(w, seg_.at0.y - off - k - ro * seg_.yu, seg_.at0.yd + k * a - ro * seg_.yud, dt,
                    hy, hv);
    d.y = off + k * ex1 + ro * y[kYu] + hy;
    d.yd = -k * a * ex1 + ro * y[kYud] + hv;
  }
  return d;
}

void CircuitReceiver::begin_segment(const Detectors& d) {
  const auto y = state();
  seg_.t0 = t_s_;
  seg_.at0 = d;
  seg_.u1 = y[kU1];
  seg_.u2 = y[kU2];
  seg_.p1 = y[kP1];
  seg_.p2 = y[kP2];
  seg_.yu = y[kYu];
  seg_.yud = y[kYud];
  const long m = local_quadrant();
  seg_.r_loop = m <= 1 ? 1.0 : -1.0;             // sign(sin 2 pi phi)
  seg_.r_out = (m == 0 || m == 3) ? 1.0 : -1.0;  // sign(cos 2 pi phi)
  now_ = d;
  edges_valid_ = false;
}

const std::array<const char*, CircuitReceiver::kSize>& CircuitReceiver::state_names() {
  static const std::array<const char*, kSize> names = {
      "vb_v", "ve_v",  "highpass_cap_v", "amp_out_v",     "u1_v",
      "u2_v", "p1_vs", "p2_vs",          "ic4_carrier_v", "ic4_carrier_v_per_s"};
  return names;
}

const char* CircuitReceiver::block_of(std::size_t index) {
  switch (index) {
    case kVb:
    case kVe:
      return "phototransistor";
    case kHpC:
      return "high-pass";
    case kVa:
      return "amplifier";
    case kU2:
    case kP2:
      return "loop filter (pin 2)";
    case kU1:
    case kP1:
      return "quadrature detector (pin 1)";
    default:
      return "output stage (IC4)";
  }
}

CircuitReceiver::CircuitReceiver(const ReceiverParams& params, const ModuleParams& module,
                                 const ReceiverInput& input,
                                 std::shared_ptr<const envelope::EnvelopeTables> tables)
    : params_(params), module_(module), input_(input), tables_(std::move(tables)) {
  validate_receiver_params(params_, module_);
  f0_hz_ = module_.f0_hz;
  tau1_s_ = params_.r3_ohm * params_.c3_f;
  tau2_s_ = params_.r2_ohm * params_.c2_f;
  system_ = std::make_unique<System>(*this);
  std::array<double, kSize> y0{};  // carriers start at 0 (any start works: see detectors_at)
  const double i_dc = params_.dark_current_a + input_.ambient_a;
  const blocks::PhototransistorDc dc = blocks::phototransistor_dc(params_, i_dc);
  y0[kVb] = dc.vb;
  y0[kVe] = dc.ve;
  y0[kHpC] = dc.ve;
  y0[kVa] = 0.0;
  quadrant_ = static_cast<long>(std::floor(4.0 * module_.phase0));
  stepper_ = make_stepper(0.0, y0);
  y_ = y0;
  Detectors d;
  d.phi = module_.phase0 - std::floor(module_.phase0);
  d.y = blocks::output_stage_input_v(params_, params_.v1_quiescent_v);
  begin_segment(d);
  foreign_a_ = 0.0;
  for (const auto& f : input_.foreign)
    if (f.start_s <= 0.0 && 0.0 < f.end_s) foreign_a_ += f.amplitude_a;
  // Starting exactly on a rising VCO edge fires the one-shot at t = 0.
  if (static_cast<double>(quadrant_) == 4.0 * module_.phase0 && local_quadrant() == 0)
    fire_one_shot();
  update_digital();
}

// CVODE's settings for this receiver's parameters.
numerics::CvodeOptions CircuitReceiver::cvode_options() const {
  numerics::CvodeOptions o;
  o.method = numerics::CvodeOptions::Method::kBdf;
  o.rel_tol = params_.rel_tol;
  o.abs_tol = params_.abs_tol;
  // Volts share abs_tol; the Butterworth carrier's velocity is in V/s, the integrals in
  // V s (scaled by the detector time constant).
  o.abs_tol_per_component.assign(kSize, params_.abs_tol);
  o.abs_tol_per_component[kYud] = params_.abs_tol * kTwoPi * params_.out_corner_hz;
  // The amplifier output only feeds the limiter, which the pulses saturate: 1000x looser
  // (1e-4 V by default) costs < 0.3 mV of analog out and saves ~30 % of the steps.
  o.abs_tol_per_component[kVa] = params_.abs_tol * 1e3;
  o.abs_tol_per_component[kP1] = o.abs_tol_per_component[kP2] = params_.abs_tol * tau1_s_;
  o.name = "receiver circuit";
  o.max_num_steps = kMaxStepsPerStop;
  return o;
}

std::unique_ptr<detail::CircuitStepper> CircuitReceiver::make_stepper(double t,
                                                                      std::span<const double> y) {
  const numerics::CvodeOptions c = cvode_options();
  if (params_.circuit_solver == CircuitSolver::kCvode)
    return std::make_unique<detail::CvodeStepper>(*system_, t, y, c);
  numerics::RosenbrockOptions o;
  // The same weights 10x looser: at equal tolerances RODAS lands 15x closer than CVODE to
  // a tight run; 10x looser it is still 2-4x closer (receiver_bench, docs/receiver.md).
  o.rel_tol = c.rel_tol * kRosenbrockTolScale;
  o.abs_tol = c.abs_tol_per_component;
  for (double& a : o.abs_tol) a *= kRosenbrockTolScale;
  o.init_step = kRosenbrockInitStepS;
  o.max_steps = kMaxStepsPerStop;
  o.name = c.name;
  return std::make_unique<detail::RosenbrockStepper>(*system_, t, y, o,
                                                     std::array<std::size_t, 2>{kU2, kP2});
}

// A copy in the same state: the plain state copied, a fresh integrator started at t_s_ from
// y_ (so the copy continues within the solver's tolerance of the original, not bit for bit).
CircuitReceiver::CircuitReceiver(const CircuitReceiver& o)
    : params_(o.params_),
      module_(o.module_),
      input_(o.input_),
      t_s_(o.t_s_),
      y_(o.y_),
      quadrant_(o.quadrant_),
      seg_(o.seg_),
      now_(o.now_),
      tau1_s_(o.tau1_s_),
      tau2_s_(o.tau2_s_),
      led_on_(o.led_on_),
      led_off_s_(o.led_off_s_),
      foreign_a_(o.foreign_a_),
      digital_(o.digital_),
      pulses_(o.pulses_),
      f0_hz_(o.f0_hz_),
      log_pulses_(o.log_pulses_),
      pulse_log_(o.pulse_log_),
      settled_cache_(o.settled_cache_),
      tables_(o.tables_) {
  system_ = std::make_unique<System>(*this);
  stepper_ = make_stepper(t_s_, y_);
}

std::unique_ptr<Receiver> CircuitReceiver::clone() const {
  return std::unique_ptr<Receiver>(new CircuitReceiver(*this));
}

CircuitReceiver::~CircuitReceiver() = default;

std::span<const double> CircuitReceiver::state() const { return y_; }
numerics::CvodeStats CircuitReceiver::stats() const {
  numerics::CvodeStats s = stepper_->stats();
  s.steps += stats_done_.steps;
  s.rhs_evals += stats_done_.rhs_evals;
  s.jac_evals += stats_done_.jac_evals;
  s.root_evals += stats_done_.root_evals + edge_evals_;  // edges are located here, not by CVODE
  s.error_test_fails += stats_done_.error_test_fails;
  return s;
}

double CircuitReceiver::total_photocurrent_a(double t) const {
  double i =
      params_.dark_current_a +
      blocks::ambient_a(input_.ambient_a, input_.ambient_ripple_a, input_.ambient_ripple_hz, t) +
      foreign_a_;
  if (led_on_) i += input_.pulse_photocurrent_a;
  return i;
}

double CircuitReceiver::switched_light_a() const {
  return foreign_a_ + (led_on_ ? input_.pulse_photocurrent_a : 0.0);
}

double CircuitReceiver::next_foreign_edge_s(double after_s) const {
  double next = std::numeric_limits<double>::infinity();
  for (const auto& f : input_.foreign) {
    if (f.amplitude_a == 0.0) continue;  // no edge in the photocurrent
    if (f.start_s > after_s) next = std::min(next, f.start_s);
    if (f.end_s > after_s) next = std::min(next, f.end_s);
  }
  return next;
}

void CircuitReceiver::set_input(const ReceiverInput& input) {
  // A restart is needed only where the right-hand side jumps: the photocurrent now, or
  // the ripple's law. A new pulse photocurrent while the LED is off changes nothing yet.
  const double i_before = total_photocurrent_a(t_s_);
  const bool same_ripple = input.ambient_ripple_a == input_.ambient_ripple_a &&
                           input.ambient_ripple_hz == input_.ambient_ripple_hz;
  input_ = input;
  settled_cache_.reset();
  foreign_a_ = 0.0;
  for (const auto& f : input_.foreign)
    if (f.start_s <= t_s_ && t_s_ < f.end_s) foreign_a_ += f.amplitude_a;
  if (!same_ripple || total_photocurrent_a(t_s_) != i_before) restart();
}

void CircuitReceiver::restart() {
  const numerics::CvodeStats s = stepper_->stats();  // CVodeReInit zeroes the counters
  stats_done_.steps += s.steps;
  stats_done_.rhs_evals += s.rhs_evals;
  stats_done_.jac_evals += s.jac_evals;
  stats_done_.root_evals += s.root_evals;
  stats_done_.error_test_fails += s.error_test_fails;
  ++restarts_;
  // Re-base the integrals at 0 (only their differences within a segment are used), so
  // their relative tolerance never loosens as they grow.
  seg_.p1 -= y_[kP1];
  seg_.p2 -= y_[kP2];
  y_[kP1] = y_[kP2] = 0.0;
  stepper_->reset(t_s_, y_);
  edges_valid_ = false;
}

void CircuitReceiver::fire_one_shot() {
  led_on_ = true;
  led_off_s_ = t_s_ + params_.pulse_width_s;
  ++pulses_;
  if (log_pulses_) pulse_log_.push_back(t_s_);
}

void CircuitReceiver::set_vco_offset_hz(double offset_hz) {
  const double f0 = module_.f0_hz + offset_hz;
  if (f0 == f0_hz_) return;
  if (!(f0 > 0.0))
    throw InputError("receiver circuit: VCO rate " + std::to_string(f0) +
                     " Hz after an offset of " + std::to_string(offset_hz) + " Hz");
  // The phase so far at the old rate, from here on at the new one.
  begin_segment(detectors_at(t_s_, y_));
  f0_hz_ = f0;
}

double CircuitReceiver::earliest_next_fire_s() const {
  const double phase = phase_cycles();
  const double left = std::floor(phase) + 1.0 - phase;  // in (0, 1]
  // The fastest rate, with a margin for the edges' location tolerance.
  const double fastest_hz = f0_hz_ * (1.0 + params_.vco_clamp) * (1.0 + 1e-9);
  return t_s_ + std::max(1e-9, left / fastest_hz);
}

void CircuitReceiver::set_pulse_log(bool on) {
  if (on && !log_pulses_ && led_on_) pulse_log_.push_back(last_pulse_start_s());  // lit now
  if (!on) pulse_log_.clear();
  log_pulses_ = on;
}

void CircuitReceiver::forget_pulses_before(double t_s) {
  std::size_t n = 0;
  while (n < pulse_log_.size() && pulse_log_[n] + params_.pulse_width_s <= t_s) ++n;
  pulse_log_.erase(pulse_log_.begin(), pulse_log_.begin() + static_cast<std::ptrdiff_t>(n));
}

void CircuitReceiver::advance_to(double t_end) {
  if (!(t_end >= t_s_))
    throw NumericalError("receiver circuit", t_s_,
                         "advance_to a time in the past: " + std::to_string(t_end));
  while (t_s_ < t_end) {
    double t_stop = t_end;
    // A pulse end is an edge only if the pulse lights the detector (a dark module's LED
    // edges leave the right-hand side unchanged, and are not stopped at or restarted on).
    if (led_on_ && input_.pulse_photocurrent_a != 0.0) t_stop = std::min(t_stop, led_off_s_);
    const double t_foreign = next_foreign_edge_s(t_s_);
    t_stop = std::min(t_stop, t_foreign);
    Event r;
    try {
      r = next_event(t_stop);
    } catch (const std::exception& e) {
      rethrow_named(e, stepper_->time());
    }
    now_ = detectors_at(t_s_, y_);
    const double light_before_a = switched_light_a();
    if (r.root) {
      Detectors d = now_;
      const int clamp = seg_.clamp;
      if (r.directions[0] != 0) {
        ++quadrant_;
        const long q = local_quadrant();
        d.phi = static_cast<double>(q) / 4.0;  // snap onto the boundary (0 at a whole cycle)
        if (q == 0) fire_one_shot();           // rising VCO edge
      }
      begin_segment(d);
      // Entering (+1 rising / -1 falling) or leaving a clamp limit.
      if (r.directions[1] != 0)
        seg_.clamp = r.directions[1] > 0 ? 1 : 0;
      else if (r.directions[2] != 0)
        seg_.clamp = r.directions[2] < 0 ? -1 : 0;
      else
        seg_.clamp = clamp;
    }
    if (led_on_ && t_s_ >= led_off_s_) led_on_ = false;
    if (t_s_ >= t_foreign) {
      foreign_a_ = 0.0;
      for (const auto& f : input_.foreign)
        if (f.start_s <= t_s_ && t_s_ < f.end_s) foreign_a_ += f.amplitude_a;
    }
    // Restart only where the photocurrent actually jumps.
    if (switched_light_a() != light_before_a) restart();
    update_digital();
  }
}

namespace {
// g crossed zero going from g_lo to g_hi (a zero at the start is not a crossing).
bool crosses(double g_lo, double g_hi) {
  return (g_lo < 0.0 && g_hi >= 0.0) || (g_lo > 0.0 && g_hi <= 0.0);
}
}  // namespace

// Steps CVODE (one internal step at a time, never past t_stop) until one of the edge
// functions crosses zero inside a step or t_stop is reached. A crossing is located on
// CVODE's dense output by the Illinois method to CVODE's own root tolerance and returned
// just past the root, as CVODE's root finder would: the edge is never stepped over.
CircuitReceiver::Event CircuitReceiver::next_event(double t_stop) {
  Event ev;
  for (long steps = 0;; ++steps) {
    // CVODE's own work limit counts the steps of one CVode call, here always one.
    if (steps > kMaxStepsPerStop)
      throw NumericalError("receiver circuit", t_s_,
                           "more than " + std::to_string(kMaxStepsPerStop) +
                               " CVODE steps without reaching the next edge or stop");
    // An unexamined stretch (t_s_, t_hi] of the last step (never beyond t_stop).
    const double t_hi = std::min(stepper_->time(), t_stop);
    if (t_hi > t_s_) {
      if (!edges_valid_) {
        edges_lo_ = edges(t_s_, y_);
        edges_valid_ = true;
      }
      std::span<const double> y_hi = stepper_->state();
      std::array<double, kSize> y_stop{};
      if (t_hi < stepper_->time()) {
        stepper_->interpolate(t_hi, y_stop);
        y_hi = y_stop;
      }
      const Edges g_hi = edges(t_hi, y_hi);
      bool any = false;
      for (int i = 0; i < 3; ++i) any = any || crosses(edges_lo_.g[i], g_hi.g[i]);
      if (!any) {
        t_s_ = t_hi;
        std::copy(y_hi.begin(), y_hi.end(), y_.begin());
        edges_lo_ = g_hi;
      } else {
        locate_edge(t_hi, g_hi, ev);
        return ev;
      }
    }
    if (t_s_ >= t_stop) return ev;
    stepper_->step(t_stop);
  }
}

// Illinois (modified regula falsi) on the interpolated edge functions over (t_s_, t_hi];
// sets t_s_, y_ just past the first crossing and the crossing directions in ev.
void CircuitReceiver::locate_edge(double t_hi, Edges g_hi, Event& ev) {
  double t_lo = t_s_;
  Edges g_lo = edges_lo_;
  const double h = t_hi - t_lo;
  const double tol = 100.0 * std::numeric_limits<double>::epsilon() * (std::abs(t_hi) + h);
  std::array<double, kSize> y_mid{};
  double alpha = 1.0;
  int side = 0, side_prev = 0;
  while (t_hi - t_lo > tol) {
    // The crossing function whose secant root lies earliest drives the iteration.
    int imax = -1;
    double best = -1.0;
    for (int i = 0; i < 3; ++i)
      if (crosses(g_lo.g[i], g_hi.g[i])) {
        const double f = std::abs(g_hi.g[i] / (g_hi.g[i] - alpha * g_lo.g[i]));
        if (f > best) {
          best = f;
          imax = i;
        }
      }
    if (side != 0 && side == side_prev)
      alpha = side == 2 ? alpha * 2.0 : alpha * 0.5;
    else
      alpha = 1.0;
    const double gh = g_hi.g[imax], gl = g_lo.g[imax];
    double t_mid = t_hi - (t_hi - t_lo) * gh / (gh - alpha * gl);
    // Keep t_mid strictly inside, at least half a tolerance from either end.
    const double w = t_hi - t_lo;
    if (!(t_mid - t_lo >= 0.5 * tol)) t_mid = t_lo + std::min(0.5 * w, 0.5 * tol);
    if (!(t_hi - t_mid >= 0.5 * tol)) t_mid = t_hi - std::min(0.5 * w, 0.5 * tol);
    stepper_->interpolate_edge_states(t_mid, y_mid);
    const Edges g_mid = edges(t_mid, y_mid);
    bool left = false;
    for (int i = 0; i < 3; ++i) left = left || crosses(g_lo.g[i], g_mid.g[i]);
    side_prev = side;
    if (left) {
      t_hi = t_mid;
      g_hi = g_mid;
      side = 1;
    } else {
      t_lo = t_mid;
      g_lo = g_mid;
      side = 2;
    }
  }
  ev.root = true;
  for (int i = 0; i < 3; ++i)
    ev.directions[i] = crosses(g_lo.g[i], g_hi.g[i]) ? (g_hi.g[i] > g_lo.g[i] ? 1 : -1) : 0;
  // A rising VCO edge fires a lit pulse and restarts there: take the state at the edge as
  // accurately as a step end (the interpolant suffices for the closed forms elsewhere).
  const bool fires_lit =
      ev.directions[0] != 0 && local_quadrant() == 3 && input_.pulse_photocurrent_a != 0.0;
  if (fires_lit) {
    stepper_->state_for_restart(t_hi, y_);
  } else if (t_hi == stepper_->time()) {
    const auto y = stepper_->state();
    std::copy(y.begin(), y.end(), y_.begin());
  } else {
    stepper_->interpolate(t_hi, y_);
  }
  t_s_ = t_hi;
}

void CircuitReceiver::update_digital() {
  const double th = digital_threshold_v(params_);
  const double rise = now_.e1;
  if (!digital_ && rise > th) digital_ = true;
  if (digital_ && rise < th * (1.0 - params_.digital_hysteresis)) digital_ = false;
}

double CircuitReceiver::analog_out_v() const { return blocks::output_clamp_v(params_, now_.y); }

double CircuitReceiver::vco_hz() const { return blocks::vco_hz(params_, f0_hz_, v2_v()); }

double CircuitReceiver::limiter_out_v() const { return blocks::limiter_v(params_, state()[kVa]); }

double CircuitReceiver::settled_analog_out_v() const {
  if (!settled_cache_) {
    if (!tables_) tables_ = envelope::load_tables(params_, module_);
    settled_cache_ = envelope::settled_analog_out_v(*tables_, params_, input_.pulse_photocurrent_a,
                                                    input_.ambient_a);
  }
  return *settled_cache_;
}

// Re-throws a solver failure naming the receiver block that was changing fastest
// relative to its tolerance (the likely culprit), the time and every named state.
void CircuitReceiver::rethrow_named(const std::exception& e, double t) const {
  auto y = state();
  std::array<double, kSize> ydot{};
  std::size_t worst = 0;
  double worst_rate = -1.0;
  bool finite = true;
  try {
    std::array<double, kSize> ycopy{};
    std::copy(y.begin(), y.end(), ycopy.begin());
    system_->rhs(t, ycopy, ydot);
  } catch (...) {
    finite = false;
  }
  for (std::size_t i = 0; i < kSize; ++i) {
    const double scale = params_.rel_tol * std::abs(y[i]) + params_.abs_tol;
    const double rate = std::isfinite(ydot[i]) && std::isfinite(y[i]) && finite
                            ? std::abs(ydot[i]) / scale
                            : std::numeric_limits<double>::infinity();
    if (rate > worst_rate) {
      worst_rate = rate;
      worst = i;
    }
  }
  std::ostringstream os;
  os << "block " << block_of(worst) << " (state " << state_names()[worst] << "): " << e.what()
     << "; state:";
  for (std::size_t i = 0; i < kSize; ++i) os << " " << state_names()[i] << "=" << y[i];
  os << " phi=" << now_.phi << " v1_rise_v=" << now_.e1 << " v2_rise_v=" << now_.e2
     << " ic4_y_v=" << now_.y << " led_on=" << led_on_ << " quadrant=" << quadrant_;
  throw NumericalError(std::string("receiver circuit/") + block_of(worst), t, os.str());
}

}  // namespace skinsim::hardware_models
