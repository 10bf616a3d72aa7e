// The CVODE wrapper against closed forms: decay, a harmonic oscillator's root times,
// stop-time exactness, reset after a discontinuity, error reporting, and one-step mode
// with dense output.
#include "skinsim/numerics/cvode.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "skinsim/core/error.h"

namespace skinsim::numerics {
namespace {

struct Decay : OdeSystem {
  double k = 3.0, bias = 0.0;
  std::size_t size() const override { return 1; }
  void rhs(double, std::span<const double> y, std::span<double> dy) override {
    dy[0] = -k * y[0] + bias;
  }
};

// x'' = -x, root on x = 0: crossings at pi/2 + k pi for x(0)=1, v(0)=0.
struct Oscillator : OdeSystem {
  std::size_t size() const override { return 2; }
  void rhs(double, std::span<const double> y, std::span<double> dy) override {
    dy[0] = y[1];
    dy[1] = -y[0];
  }
  std::size_t num_roots() const override { return 1; }
  void roots(double, std::span<const double> y, std::span<double> g) override { g[0] = y[0]; }
};

struct Throws : OdeSystem {
  std::size_t size() const override { return 1; }
  void rhs(double t, std::span<const double>, std::span<double> dy) override {
    if (t > 0.5) throw std::runtime_error("model failure");
    dy[0] = 1;
  }
};

TEST(Cvode, DecayMatchesClosedFormAtManyStops) {
  Decay sys;
  const double y0 = 2.0;
  Cvode cv(sys, 0.0, std::span<const double>(&y0, 1), {.rel_tol = 1e-10, .abs_tol = 1e-14});
  for (int i = 1; i <= 1000; ++i) {
    const double t = i * 1e-3;
    const auto r = cv.advance_to(t);
    ASSERT_FALSE(r.root);
    ASSERT_EQ(r.t, t);  // lands exactly on the stop time
    ASSERT_NEAR(cv.state()[0], y0 * std::exp(-sys.k * t), 1e-8 * y0);
  }
}

TEST(Cvode, RootsFoundAtAnalyticTimes) {
  Oscillator sys;
  const double y0[2] = {1.0, 0.0};
  Cvode cv(sys, 0.0, y0,
           {.method = CvodeOptions::Method::kAdams, .rel_tol = 1e-10, .abs_tol = 1e-12});
  int found = 0;
  double t = 0;
  while (t < 10.0) {
    const auto r = cv.advance_to(10.0);
    t = r.t;
    if (!r.root) break;
    const double expected = std::numbers::pi / 2 + found * std::numbers::pi;
    EXPECT_NEAR(r.t, expected, 1e-7);
    EXPECT_EQ(r.root_directions[0], found % 2 == 0 ? -1 : 1);
    ++found;
  }
  EXPECT_EQ(found, 3);  // pi/2, 3pi/2, 5pi/2 < 10 < 7pi/2
}

TEST(Cvode, ResetHandlesDiscontinuousInput) {
  // y' = -k y + b with b switching from 0 to 1 at t = 0.3: y(t>0.3) has a closed form.
  Decay sys;
  const double y0 = 1.0;
  Cvode cv(sys, 0.0, std::span<const double>(&y0, 1), {.rel_tol = 1e-10, .abs_tol = 1e-14});
  cv.advance_to(0.3);
  sys.bias = 1.0;
  cv.reset(cv.time(), cv.state());
  cv.advance_to(1.0);
  const double y03 = std::exp(-sys.k * 0.3);
  const double inf = sys.bias / sys.k;
  EXPECT_NEAR(cv.state()[0], inf + (y03 - inf) * std::exp(-sys.k * 0.7), 1e-8);
}

TEST(Cvode, ModelExceptionPropagates) {
  Throws sys;
  const double y0 = 0;
  Cvode cv(sys, 0.0, std::span<const double>(&y0, 1));
  EXPECT_THROW(cv.advance_to(1.0), std::runtime_error);
}

TEST(Cvode, TooManyStepsIsANumericalErrorWithContext) {
  Decay sys;
  sys.k = 1e3;
  const double y0 = 1;
  Cvode cv(sys, 0.0, std::span<const double>(&y0, 1),
           {.method = CvodeOptions::Method::kAdams,
            .max_step = 1e-6,
            .max_num_steps = 10,
            .name = "decay"});
  try {
    cv.advance_to(1.0);
    FAIL() << "expected a NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_EQ(e.component(), "decay");
    EXPECT_NE(std::string(e.what()).find("CV_TOO_MUCH_WORK"), std::string::npos) << e.what();
  }
}

TEST(Cvode, PastStopTimeIsRejected) {
  Decay sys;
  const double y0 = 1;
  Cvode cv(sys, 1.0, std::span<const double>(&y0, 1));
  EXPECT_THROW(cv.advance_to(0.5), NumericalError);
}

// Stiff linear pair y' = A y with eigenvalues -1 and -1e4, optionally with its Jacobian.
struct StiffPair : OdeSystem {
  bool analytic = false;
  int jac_calls = 0;
  std::size_t size() const override { return 2; }
  void rhs(double, std::span<const double> y, std::span<double> dy) override {
    dy[0] = -y[0];
    dy[1] = y[0] - 1e4 * y[1];
  }
  bool has_jacobian() const override { return analytic; }
  bool jacobian(double, std::span<const double>, std::span<double> jac) override {
    ++jac_calls;
    jac[0] = -1.0;  // column 0: d f / d y0
    jac[1] = 1.0;
    jac[3] = -1e4;  // column 1: d f / d y1 (jac[2] = d f0 / d y1 = 0)
    return true;
  }
};

TEST(Cvode, AnalyticJacobianIsUsedAndAgreesWithTheClosedForm) {
  const double y0[2] = {1.0, 0.0};
  const double t = 0.5;
  // Closed form: y0 = e^-t, y1 = (e^-t - e^-1e4 t) / (1e4 - 1).
  const double e0 = std::exp(-t), e1 = (std::exp(-t) - std::exp(-1e4 * t)) / (1e4 - 1.0);
  for (bool analytic : {false, true}) {
    StiffPair sys;
    sys.analytic = analytic;
    Cvode cv(sys, 0.0, y0, {.rel_tol = 1e-9, .abs_tol = 1e-14});
    cv.advance_to(t);
    EXPECT_NEAR(cv.state()[0], e0, 1e-7 * e0);
    EXPECT_NEAR(cv.state()[1], e1, 1e-7 * e1);
    if (analytic) {
      EXPECT_GT(sys.jac_calls, 0);
      EXPECT_EQ(cv.stats().jac_evals, sys.jac_calls);
    } else {
      EXPECT_EQ(sys.jac_calls, 0);
    }
  }
}

// One-step mode with dense output: every step ends at or before the stop time and lands
// on it exactly, the interpolant inside each step follows the closed form, and an edge
// (x = 0 of the oscillator, with no CVODE root functions) bracketed at step ends and
// located on the interpolant is at the analytic time pi/2 + k pi.
struct FreeOscillator : OdeSystem {
  std::size_t size() const override { return 2; }
  void rhs(double, std::span<const double> y, std::span<double> dy) override {
    dy[0] = y[1];
    dy[1] = -y[0];
  }
};

TEST(Cvode, StepByStepWithDenseOutputLocatesEdgesAtAnalyticTimes) {
  FreeOscillator sys;
  const double y0[2] = {1.0, 0.0};
  Cvode cv(sys, 0.0, y0, {.rel_tol = 1e-10, .abs_tol = 1e-12});
  const double t_stop = 10.0;
  double t_lo = 0.0, x_lo = 1.0, y_mid[2] = {0.0, 0.0};
  int steps = 0, found = 0;
  while (cv.time() < t_stop) {
    const double t_hi = cv.step(t_stop);
    ++steps;
    ASSERT_LE(t_hi, t_stop);
    ASSERT_GT(t_hi, t_lo);
    const double mid = 0.5 * (t_lo + t_hi);
    cv.interpolate(mid, y_mid);
    ASSERT_NEAR(y_mid[0], std::cos(mid), 1e-7);
    const double x_hi = cv.state()[0];
    if ((x_lo < 0.0) != (x_hi < 0.0)) {  // bisect the crossing on the interpolant
      double a = t_lo, b = t_hi;
      for (int i = 0; i < 60; ++i) {
        const double m = 0.5 * (a + b);
        cv.interpolate(m, y_mid);
        ((y_mid[0] < 0.0) == (x_lo < 0.0) ? a : b) = m;
      }
      EXPECT_NEAR(b, std::numbers::pi / 2 + found * std::numbers::pi, 1e-7);
      ++found;
    }
    t_lo = t_hi;
    x_lo = x_hi;
  }
  EXPECT_EQ(cv.time(), t_stop);  // lands exactly on the stop time
  EXPECT_EQ(found, 3);           // pi/2, 3pi/2, 5pi/2 < 10 < 7pi/2
  EXPECT_GT(steps, 10);          // really one internal step per call
  EXPECT_THROW(cv.step(5.0), NumericalError);
}

}  // namespace
}  // namespace skinsim::numerics
