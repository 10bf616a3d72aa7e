// The Rosenbrock integrator against closed forms: a stiff linear system (eigenvalues -1 and
// -1e5, exact solution by its eigenvectors), the Prothero-Robinson problem (non-autonomous,
// the df/dt terms), landing on stop times, the dense output and the re-step to a time
// inside the last step.
#include "skinsim/numerics/rosenbrock.h"

#include <gtest/gtest.h>

#include <cmath>

#include "skinsim/core/error.h"

namespace skinsim::numerics {
namespace {

// y' = A y with A = [[-1, 0], [c, -1e5]]: y0(t) = e^-t, y1 = a e^-t + (y1(0) - a) e^(-1e5 t),
// a = c / (1e5 - 1).
struct StiffLinear : RosenbrockSystem {
  static constexpr double kFast = 1e5, kC = 2e4;
  double m00 = 0, m01 = 0, m10 = 0, m11 = 0, det = 1;
  std::size_t size() const override { return 2; }
  void rhs(double, std::span<const double> y, std::span<double> dy) override {
    dy[0] = -y[0];
    dy[1] = kC * y[0] - kFast * y[1];
  }
  void set_jacobian(double, std::span<const double>) override {}
  void factor(double s) override {
    m00 = s + 1.0;
    m01 = 0.0;
    m10 = -kC;
    m11 = s + kFast;
    det = m00 * m11 - m01 * m10;
  }
  void solve(std::span<double> b) const override {
    const double b0 = b[0], b1 = b[1];
    b[0] = (m11 * b0 - m01 * b1) / det;
    b[1] = (m00 * b1 - m10 * b0) / det;
  }
  static void exact(double t, double y10, double* y) {
    const double a = kC / (kFast - 1.0);
    y[0] = std::exp(-t);
    y[1] = a * std::exp(-t) + (y10 - a) * std::exp(-kFast * t);
  }
};

// Prothero-Robinson: y' = -L (y - sin t) + cos t, exact y = sin t from y(0) = 0.
struct ProtheroRobinson : RosenbrockSystem {
  static constexpr double kL = 1e6;
  double s = 1.0;
  std::size_t size() const override { return 1; }
  void rhs(double t, std::span<const double> y, std::span<double> dy) override {
    dy[0] = -kL * (y[0] - std::sin(t)) + std::cos(t);
  }
  bool time_derivative(double t, std::span<const double>, std::span<double> ft) override {
    ft[0] = kL * std::cos(t) - std::sin(t);
    return true;
  }
  void set_jacobian(double, std::span<const double>) override {}
  void factor(double shift) override { s = shift + kL; }
  void solve(std::span<double> b) const override { b[0] /= s; }
};

RosenbrockOptions options(double rel, double abs, std::size_t n) {
  RosenbrockOptions o;
  o.rel_tol = rel;
  o.abs_tol.assign(n, abs);
  return o;
}

double stiff_error_at_one(double rel) {
  StiffLinear sys;
  const double y0[2] = {1.0, 1.0};
  Rosenbrock r(sys, 0.0, y0, options(rel, rel * 1e-3, 2));
  while (r.time() < 1.0) r.step(1.0);
  double ex[2];
  StiffLinear::exact(1.0, 1.0, ex);
  return std::max(std::abs(r.state()[0] - ex[0]), std::abs(r.state()[1] - ex[1]));
}

TEST(Rosenbrock, StiffLinearSystemWithinToleranceAndConverges) {
  const double e4 = stiff_error_at_one(1e-4), e8 = stiff_error_at_one(1e-8);
  EXPECT_LT(e4, 1e-3);
  EXPECT_LT(e8, 1e-7);
  // The error follows the tolerance: 1e4 tighter, at least 100x smaller.
  EXPECT_LT(e8, e4 / 100.0);
}

TEST(Rosenbrock, StepsLandExactlyOnStopTimesAndNeverPassThem) {
  StiffLinear sys;
  const double y0[2] = {1.0, 0.0};
  Rosenbrock r(sys, 0.0, y0, options(1e-6, 1e-9, 2));
  for (int k = 1; k <= 50; ++k) {
    const double stop = 0.0137 * k;
    while (r.time() < stop) {
      const double t = r.step(stop);
      ASSERT_LE(t, stop);
    }
    ASSERT_EQ(r.time(), stop);
  }
  // A stop one ulp ahead (the same instant rounded twice) is reached, not an underflow.
  const double ulp = std::nextafter(r.time(), 1.0);
  EXPECT_EQ(r.step(ulp), ulp);
  EXPECT_THROW(r.step(r.time()), NumericalError);
}

TEST(Rosenbrock, NonAutonomousProtheroRobinsonFollowsTheExactSolution) {
  ProtheroRobinson sys;
  const double y0[1] = {0.0};
  Rosenbrock r(sys, 0.0, y0, options(1e-6, 1e-9, 1));
  double worst = 0.0;
  while (r.time() < 5.0) {
    r.step(5.0);
    worst = std::max(worst, std::abs(r.state()[0] - std::sin(r.time())));
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(r.stats().steps, 2000);  // stiffness does not force tiny steps (L-stable)
}

TEST(Rosenbrock, DenseOutputAndRestepMatchTheExactSolutionInsideASteps) {
  StiffLinear sys;
  const double y0[2] = {1.0, StiffLinear::kC / (StiffLinear::kFast - 1.0)};  // on the slow manifold
  Rosenbrock r(sys, 0.0, y0, options(1e-7, 1e-10, 2));
  double worst_interp = 0.0;
  int steps_checked = 0;
  while (r.time() < 2.0) {
    const double t0 = r.time();
    r.step(2.0);
    const double h = r.time() - t0;
    for (double f : {0.1, 0.37, 0.5, 0.81}) {
      double y[2], ex[2];
      r.interpolate(t0 + f * h, y);
      StiffLinear::exact(t0 + f * h, y0[1], ex);
      worst_interp = std::max(worst_interp, std::abs(y[0] - ex[0]));
    }
    ++steps_checked;
  }
  EXPECT_GT(steps_checked, 5);
  EXPECT_LT(worst_interp, 1e-6);
  // Re-step: integrate one more step, then recompute it to end halfway.
  const double t0 = r.time();
  r.step(3.0);
  const double t_mid = t0 + 0.5 * (r.time() - t0);
  double y[2], ex[2];
  r.restep_to(t_mid, y);
  StiffLinear::exact(t_mid, y0[1], ex);
  EXPECT_EQ(r.time(), t_mid);
  EXPECT_NEAR(y[0], ex[0], 1e-7);
  EXPECT_NEAR(y[1], ex[1], 1e-7);
  EXPECT_EQ(r.state()[0], y[0]);
}

}  // namespace
}  // namespace skinsim::numerics
