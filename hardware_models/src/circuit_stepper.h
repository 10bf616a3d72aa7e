// The integrator behind a CircuitReceiver, one internal step at a time: CVODE (BDF, the
// reference) or the Rosenbrock method (numerics/rosenbrock.h, the default). The receiver
// checks and locates its edges between steps in the same way for both.
#pragma once

#include <array>
#include <memory>
#include <span>

#include "skinsim/numerics/cvode.h"
#include "skinsim/numerics/rosenbrock.h"

namespace skinsim::hardware_models::detail {

class CircuitStepper {
 public:
  virtual ~CircuitStepper() = default;
  virtual double time() const = 0;
  virtual std::span<const double> state() const = 0;
  // One internal step, never past t_stop.
  virtual void step(double t_stop) = 0;
  // The last step's dense output at t.
  virtual void interpolate(double t, std::span<double> y) const = 0;
  // The same, required only for the states the edge functions read (kU2, kP2).
  virtual void interpolate_edge_states(double t, std::span<double> y) const { interpolate(t, y); }
  // The state at t inside the last step as accurately as at a step end (for a restart
  // there; the integrator may be left at t).
  virtual void state_for_restart(double t, std::span<double> y) = 0;
  virtual void reset(double t, std::span<const double> y) = 0;
  virtual numerics::CvodeStats stats() const = 0;
};

class CvodeStepper final : public CircuitStepper {
 public:
  CvodeStepper(numerics::OdeSystem& sys, double t0, std::span<const double> y0,
               numerics::CvodeOptions o)
      : cvode_(sys, t0, y0, std::move(o)) {}
  double time() const override { return cvode_.time(); }
  std::span<const double> state() const override { return cvode_.state(); }
  void step(double t_stop) override { cvode_.step(t_stop); }
  void interpolate(double t, std::span<double> y) const override { cvode_.interpolate(t, y); }
  void state_for_restart(double t, std::span<double> y) override {
    if (t == cvode_.time()) {
      const auto s = cvode_.state();
      std::copy(s.begin(), s.end(), y.begin());
    } else {
      cvode_.interpolate(t, y);
    }
  }
  void reset(double t, std::span<const double> y) override { cvode_.reset(t, y); }
  numerics::CvodeStats stats() const override { return cvode_.stats(); }

 private:
  numerics::Cvode cvode_;
};

class RosenbrockStepper final : public CircuitStepper {
 public:
  RosenbrockStepper(numerics::RosenbrockSystem& sys, double t0, std::span<const double> y0,
                    numerics::RosenbrockOptions o, std::array<std::size_t, 2> edge_states)
      : ros_(sys, t0, y0, std::move(o)), edge_states_(edge_states) {}
  double time() const override { return ros_.time(); }
  std::span<const double> state() const override { return ros_.state(); }
  void step(double t_stop) override { ros_.step(t_stop); }
  void interpolate(double t, std::span<double> y) const override { ros_.interpolate(t, y); }
  void interpolate_edge_states(double t, std::span<double> y) const override {
    ros_.interpolate(t, y, edge_states_);
  }
  void state_for_restart(double t, std::span<double> y) override {
    if (t == ros_.time()) {
      const auto s = ros_.state();
      std::copy(s.begin(), s.end(), y.begin());
    } else {
      ros_.restep_to(t, y);
    }
  }
  // Counters restart with the integrator, as CVODE's do.
  void reset(double t, std::span<const double> y) override {
    ros_.reset(t, y);
    base_ = ros_.stats();
  }
  numerics::CvodeStats stats() const override {
    const numerics::RosenbrockStats& s = ros_.stats();
    numerics::CvodeStats c;
    c.steps = s.steps - base_.steps;
    c.rhs_evals = s.rhs_evals - base_.rhs_evals;
    c.jac_evals = s.jac_evals - base_.jac_evals;
    c.error_test_fails = s.rejected - base_.rejected;
    return c;
  }

 private:
  numerics::Rosenbrock ros_;
  std::array<std::size_t, 2> edge_states_;
  numerics::RosenbrockStats base_;
};

}  // namespace skinsim::hardware_models::detail
