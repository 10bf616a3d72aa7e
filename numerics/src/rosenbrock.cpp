// RODAS (Hairer & Wanner, "Solving ODEs II", section IV.7; the coefficients of their code
// rodas.f) in the transformed form that needs no products with J: with M = I/(gamma h) - J,
//   M k_i = f(t + c_i h, y + sum_j a_ij k_j) + d_i h f_t + sum_j c_ij k_j / h,
// y_new = y + sum_j a_6j k_j + k_6 (stiffly accurate; k_6 is the embedded error estimate).
#include "skinsim/numerics/rosenbrock.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "skinsim/core/error.h"

namespace skinsim::numerics {
namespace {

constexpr double kGamma = 0.25;
constexpr double kC2 = 0.386, kC3 = 0.21, kC4 = 0.63;
constexpr double kD1 = 0.25, kD2 = -0.1043, kD3 = 0.1035, kD4 = -0.0362;
constexpr double kA21 = 1.544;
constexpr double kA31 = 0.9466785280815826, kA32 = 0.2557011698983284;
constexpr double kA41 = 3.314825187068521, kA42 = 2.896124015972201, kA43 = 0.9986419139977817;
constexpr double kA51 = 1.221224509226641, kA52 = 6.019134481288629, kA53 = 12.53708332932087,
                 kA54 = -0.687886036105895;
constexpr double kC21 = -5.6688;
constexpr double kC31 = -2.430093356833875, kC32 = -0.2063599157091915;
constexpr double kC41 = -0.1073529058151375, kC42 = -9.594562251023355, kC43 = -20.47028614809616;
constexpr double kC51 = 7.496443313967647, kC52 = -10.24680431464352, kC53 = -33.99990352819905,
                 kC54 = 11.7089089320616;
constexpr double kC61 = 8.083246795921522, kC62 = -7.981132988064893, kC63 = -31.52159432874371,
                 kC64 = 16.31930543123136, kC65 = -6.058818238834054;

// Step-size controller: h_new = h * clamp(kSafety * err^(-1/4), kMinFactor, kMaxFactor).
constexpr double kSafety = 0.9, kMinFactor = 0.2, kMaxFactor = 6.0;

double factor_for(double err) {
  if (!(err == err)) return kMinFactor;  // NaN: the step overflowed somewhere
  if (err <= 0.0) return kMaxFactor;
  return std::clamp(kSafety / std::sqrt(std::sqrt(err)), kMinFactor, kMaxFactor);
}

}  // namespace

Rosenbrock::Rosenbrock(RosenbrockSystem& system, double t0, std::span<const double> y0,
                       RosenbrockOptions options)
    : sys_(system), opt_(std::move(options)), n_(system.size()), t_(t0), t_prev_(t0) {
  if (y0.size() != n_) throw NumericalError(opt_.name, t0, "initial state has the wrong size");
  if (opt_.abs_tol.size() != n_)
    throw NumericalError(opt_.name, t0, "abs_tol needs one value per component");
  y_.assign(y0.begin(), y0.end());
  for (auto* v : {&f_, &y_prev_, &f_prev_, &y_new_, &ft_, &stage_, &rhs_}) v->assign(n_, 0.0);
  for (auto& k : k_) k.assign(n_, 0.0);
  y_prev_ = y_;
  h_ = opt_.init_step;
}

double Rosenbrock::wrms(std::span<const double> v, std::span<const double> ya,
                        std::span<const double> yb) const {
  double sum = 0.0;
  for (std::size_t i = 0; i < n_; ++i) {
    const double sc = opt_.abs_tol[i] + opt_.rel_tol * std::max(std::abs(ya[i]), std::abs(yb[i]));
    const double r = v[i] / sc;
    sum += r * r;
  }
  return std::sqrt(sum / static_cast<double>(n_));
}

// Hairer's first guess: 1 % of the state's size over its rate, in the tolerance norm.
double Rosenbrock::initial_step(double t_stop) {
  const double d0 = wrms(y_, y_, y_), d1 = wrms(f_, y_, y_);
  double h = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 * (t_stop - t_) : 0.01 * d0 / d1;
  if (opt_.max_step > 0.0) h = std::min(h, opt_.max_step);
  return h;
}

// y_ / f_ at t_ are the base point; J is kept by the system.
double Rosenbrock::attempt(double h) {
  const std::size_t n = n_;
  sys_.factor(1.0 / (kGamma * h));
  const double ih = 1.0 / h;
  auto& k1 = k_[0];
  auto& k2 = k_[1];
  auto& k3 = k_[2];
  auto& k4 = k_[3];
  auto& k5 = k_[4];
  auto& k6 = k_[5];
  for (std::size_t i = 0; i < n; ++i) k1[i] = f_[i] + (has_ft_ ? h * kD1 * ft_[i] : 0.0);
  sys_.solve(k1);

  for (std::size_t i = 0; i < n; ++i) stage_[i] = y_[i] + kA21 * k1[i];
  sys_.rhs(t_ + kC2 * h, stage_, rhs_);
  for (std::size_t i = 0; i < n; ++i)
    k2[i] = rhs_[i] + (has_ft_ ? h * kD2 * ft_[i] : 0.0) + kC21 * k1[i] * ih;
  sys_.solve(k2);

  for (std::size_t i = 0; i < n; ++i) stage_[i] = y_[i] + kA31 * k1[i] + kA32 * k2[i];
  sys_.rhs(t_ + kC3 * h, stage_, rhs_);
  for (std::size_t i = 0; i < n; ++i)
    k3[i] = rhs_[i] + (has_ft_ ? h * kD3 * ft_[i] : 0.0) + (kC31 * k1[i] + kC32 * k2[i]) * ih;
  sys_.solve(k3);

  for (std::size_t i = 0; i < n; ++i)
    stage_[i] = y_[i] + kA41 * k1[i] + kA42 * k2[i] + kA43 * k3[i];
  sys_.rhs(t_ + kC4 * h, stage_, rhs_);
  for (std::size_t i = 0; i < n; ++i)
    k4[i] = rhs_[i] + (has_ft_ ? h * kD4 * ft_[i] : 0.0) +
            (kC41 * k1[i] + kC42 * k2[i] + kC43 * k3[i]) * ih;
  sys_.solve(k4);

  for (std::size_t i = 0; i < n; ++i)
    stage_[i] = y_[i] + kA51 * k1[i] + kA52 * k2[i] + kA53 * k3[i] + kA54 * k4[i];
  sys_.rhs(t_ + h, stage_, rhs_);
  for (std::size_t i = 0; i < n; ++i)
    k5[i] = rhs_[i] + (kC51 * k1[i] + kC52 * k2[i] + kC53 * k3[i] + kC54 * k4[i]) * ih;
  sys_.solve(k5);

  for (std::size_t i = 0; i < n; ++i) stage_[i] += k5[i];
  sys_.rhs(t_ + h, stage_, rhs_);
  for (std::size_t i = 0; i < n; ++i)
    k6[i] =
        rhs_[i] + (kC61 * k1[i] + kC62 * k2[i] + kC63 * k3[i] + kC64 * k4[i] + kC65 * k5[i]) * ih;
  sys_.solve(k6);

  for (std::size_t i = 0; i < n; ++i) y_new_[i] = stage_[i] + k6[i];
  stats_.rhs_evals += 5;
  return wrms(k6, y_, y_new_);
}

double Rosenbrock::step(double t_stop) {
  if (!(t_stop > t_)) throw NumericalError(opt_.name, t_, "step towards a time not ahead");
  if (!f_valid_) {
    sys_.rhs(t_, y_, f_);
    ++stats_.rhs_evals;
    f_valid_ = true;
  }
  if (!jac_valid_) {
    sys_.set_jacobian(t_, y_);
    has_ft_ = sys_.time_derivative(t_, y_, ft_);
    ++stats_.jac_evals;
    jac_valid_ = true;
  }
  if (!(h_ > 0.0)) h_ = initial_step(t_stop);
  // A stop within round-off of t (two roundings of the same instant): one Euler step of
  // that length, which is exact to far below the tolerance, instead of an underflow.
  const double eps = std::numeric_limits<double>::epsilon();
  if (t_stop - t_ <= 64.0 * eps * std::max(std::abs(t_), std::abs(t_stop))) {
    t_prev_ = t_;
    y_prev_ = y_;
    f_prev_ = f_;
    for (std::size_t i = 0; i < n_; ++i) y_[i] += (t_stop - t_) * f_[i];
    t_ = t_stop;
    ++stats_.steps;
    return t_;
  }
  for (long tries = 0;; ++tries) {
    if (tries > opt_.max_steps) throw NumericalError(opt_.name, t_, "too many rejected steps");
    const double remaining = t_stop - t_;
    double h = h_;
    if (opt_.max_step > 0.0) h = std::min(h, opt_.max_step);
    // Land on t_stop; stretch by up to 25 % (not after a rejection, which must shrink) or
    // halve the rest, never leave a sliver.
    const bool lands = remaining <= (tries == 0 ? 1.25 : 1.0) * h;
    if (lands)
      h = remaining;
    else if (remaining < 2.0 * h)
      h = 0.5 * remaining;
    if (!(h > 16.0 * eps * std::abs(t_)))
      throw NumericalError(opt_.name, t_, "step size underflow (h = " + std::to_string(h) + ")");
    const double err = attempt(h);
    const double fac = factor_for(err);
    if (err <= 1.0) {
      t_prev_ = t_;
      std::swap(y_prev_, y_);
      std::swap(f_prev_, f_);
      std::swap(y_, y_new_);
      t_ = lands ? t_stop : t_ + h;
      // A step shortened to land keeps the controller's larger estimate.
      h_ = (lands && fac >= 1.0) ? std::max(h_, fac * h) : fac * h;
      sys_.rhs(t_, y_, f_);  // the next step's first stage and the interpolant's end slope
      ++stats_.rhs_evals;
      ++stats_.steps;
      jac_valid_ = false;  // evaluated when the next step starts (a reset may come first)
      return t_;
    }
    ++stats_.rejected;
    h_ = fac * h;
  }
}

void Rosenbrock::interpolate(double t, std::span<double> y) const {
  const double h = t_ - t_prev_;
  if (!(h > 0.0)) {
    std::copy(y_.begin(), y_.end(), y.begin());
    return;
  }
  const double s = (t - t_prev_) / h;
  // Cubic Hermite: values and slopes at both ends of the step.
  const double h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s), h10 = s * (1.0 - s) * (1.0 - s);
  const double h01 = s * s * (3.0 - 2.0 * s), h11 = s * s * (s - 1.0);
  for (std::size_t i = 0; i < n_; ++i)
    y[i] = h00 * y_prev_[i] + h10 * h * f_prev_[i] + h01 * y_[i] + h11 * h * f_[i];
}

void Rosenbrock::interpolate(double t, std::span<double> y,
                             std::span<const std::size_t> components) const {
  const double h = t_ - t_prev_;
  const double s = h > 0.0 ? (t - t_prev_) / h : 1.0;
  const double h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s), h10 = s * (1.0 - s) * (1.0 - s);
  const double h01 = s * s * (3.0 - 2.0 * s), h11 = s * s * (s - 1.0);
  for (const std::size_t i : components)
    y[i] = h00 * y_prev_[i] + h10 * h * f_prev_[i] + h01 * y_[i] + h11 * h * f_[i];
}

void Rosenbrock::restep_to(double t, std::span<double> y) {
  if (!(t > t_prev_ && t <= t_))
    throw NumericalError(opt_.name, t, "restep_to outside the last step");
  const double h_keep = h_;
  std::swap(y_, y_prev_);  // back to the step's start
  std::swap(f_, f_prev_);
  t_ = t_prev_;
  sys_.set_jacobian(t_, y_);
  has_ft_ = sys_.time_derivative(t_, y_, ft_);
  ++stats_.jac_evals;
  attempt(t - t_);
  ++stats_.steps;
  std::swap(y_, y_new_);
  t_ = t;
  t_prev_ = t;  // no interpolant across the recomputed step
  std::copy(y_.begin(), y_.end(), y.begin());
  f_valid_ = jac_valid_ = false;
  h_ = h_keep;
}

void Rosenbrock::reset(double t, std::span<const double> y) {
  t_ = t_prev_ = t;
  std::copy(y.begin(), y.end(), y_.begin());
  y_prev_ = y_;
  f_valid_ = jac_valid_ = false;
  if (opt_.init_step > 0.0) h_ = h_ > 0.0 ? std::min(h_, opt_.init_step) : opt_.init_step;
}

}  // namespace skinsim::numerics
