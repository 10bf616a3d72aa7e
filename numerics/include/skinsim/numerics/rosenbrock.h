// A one-step stiff integrator: the Rosenbrock method RODAS of Hairer & Wanner (order 4 with
// an embedded order-3 error estimate, L-stable, stiffly accurate; "Solving Ordinary
// Differential Equations II", 2nd ed., section IV.7) with step-size control.
//
// Why beside CVODE: a Rosenbrock step solves linear systems with one matrix
// shift*I - J(t_n, y_n) and iterates nothing, and a one-step method restarts after a
// discontinuity at no cost (no order ramp-up). The system provides the Jacobian and the
// solve, so a structured Jacobian (block triangular, a few nonzeros) is solved in a few
// flops instead of a dense LU.
//
// Step semantics mirror numerics::Cvode's step-by-step use: step(t_stop) takes one accepted
// step, never past t_stop (landing exactly on it); interpolate(t, y) evaluates a cubic
// Hermite interpolant inside the last step; restep_to(t, y) recomputes the last step so
// that it ends exactly at t (a state as accurate as any step end, for a restart there);
// reset(t, y) restarts after a discontinuity. Everything is plain arithmetic in a fixed
// order: the same inputs give bit-identical results.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace skinsim::numerics {

// dy/dt = f(t, y) with the Jacobian supplied by the system itself.
class RosenbrockSystem {
 public:
  virtual ~RosenbrockSystem() = default;
  virtual std::size_t size() const = 0;
  virtual void rhs(double t, std::span<const double> y, std::span<double> ydot) = 0;
  // df/dt at (t, y) for a non-autonomous system; false if it is zero (skips the terms).
  virtual bool time_derivative(double /*t*/, std::span<const double> /*y*/,
                               std::span<double> /*ft*/) {
    return false;
  }
  // Evaluates and keeps J = df/dy at (t, y).
  virtual void set_jacobian(double t, std::span<const double> y) = 0;
  // Prepares solves with M = shift * I - J (the kept J).
  virtual void factor(double shift) = 0;
  // b <- M^-1 b.
  virtual void solve(std::span<double> b) const = 0;
};

struct RosenbrockOptions {
  double rel_tol = 1e-6;
  std::vector<double> abs_tol;  // one per component
  double max_step = 0.0;        // 0 = no limit
  double init_step = 0.0;   // first step, and the largest first step after a reset; 0 = estimate
  long max_steps = 500000;  // per step() call (rejections included)
  std::string name = "rosenbrock";
};

struct RosenbrockStats {
  long steps = 0, rhs_evals = 0, jac_evals = 0, rejected = 0;
};

class Rosenbrock {
 public:
  Rosenbrock(RosenbrockSystem& system, double t0, std::span<const double> y0,
             RosenbrockOptions options);
  // One accepted step towards t_stop (never past it); returns the time reached, exactly
  // t_stop when it is reached.
  double step(double t_stop);
  // The last step's cubic Hermite interpolant at t (t within that step).
  void interpolate(double t, std::span<double> y) const;
  // The same for the listed components only (the others of y are left as they are).
  void interpolate(double t, std::span<double> y, std::span<const std::size_t> components) const;
  // Recomputes the last step from its start to t (t within it) as one step, writes the
  // state at t to y and makes (t, y) the current point.
  void restep_to(double t, std::span<double> y);
  // Restarts at (t, y) after a discontinuity; keeps the step-size estimate (at most
  // init_step when set).
  void reset(double t, std::span<const double> y);
  double time() const { return t_; }
  std::span<const double> state() const { return y_; }
  double last_step() const { return t_ - t_prev_; }
  const RosenbrockStats& stats() const { return stats_; }

 private:
  // One RODAS step of size h from (t_prev_... current point); returns the error norm and
  // writes the new state into y_new_.
  double attempt(double h);
  double initial_step(double t_stop);
  double wrms(std::span<const double> v, std::span<const double> ya,
              std::span<const double> yb) const;

  RosenbrockSystem& sys_;
  RosenbrockOptions opt_;
  std::size_t n_;
  double t_ = 0.0, t_prev_ = 0.0;
  double h_ = 0.0;  // the controller's next step size (0 = estimate)
  bool f_valid_ = false, jac_valid_ = false, has_ft_ = false;
  std::vector<double> y_, f_, y_prev_, f_prev_, y_new_, ft_, stage_, rhs_;
  std::vector<double> k_[6];
  RosenbrockStats stats_;
};

}  // namespace skinsim::numerics
