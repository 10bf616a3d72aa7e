// CVODE, wrapped: one object owns the SUNDIALS context, vector, matrix, linear and
// nonlinear solvers and the integrator memory, and frees them in its destructor.
// Every SUNDIALS return code is checked; a failure throws skinsim::NumericalError naming
// the system, the time and the state.
//
// Step semantics of advance_to(t_stop):
//   set CVODE's stop time to t_stop (so it never integrates past it)
//   integrate; if a root g_i(t, y) = 0 is crossed first, return there (root = true)
//   otherwise return at exactly t_stop
// After a discontinuity in the right-hand side (a pulse edge, a new command) call
// reset(t, y) so the multistep history does not straddle the edge.
//
// Step-by-step use (edges located by the caller, in compiled code, not as CVODE roots):
//   step(t_stop) takes one internal step, never past t_stop, and returns where it landed;
//   interpolate(t, y) evaluates CVODE's dense output anywhere in that last step, so a
//   caller can check its own edge functions at each step end, locate a crossing inside
//   the step and then reset() there (an edge is never stepped over).
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace skinsim::numerics {

// dy/dt = f(t, y), with optional root functions g(t, y).
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual std::size_t size() const = 0;
  virtual void rhs(double t, std::span<const double> y, std::span<double> ydot) = 0;
  virtual std::size_t num_roots() const { return 0; }
  virtual void roots(double /*t*/, std::span<const double> /*y*/, std::span<double> /*g*/) {}
  // Optional analytic Jacobian for BDF: when has_jacobian() is true, CVODE calls
  // jacobian() instead of building one by finite differences. jac is column-major,
  // jac[j * size() + i] = d f_i / d y_j, zeroed before the call; return false for a
  // recoverable failure (CVODE then retries with a smaller step).
  virtual bool has_jacobian() const { return false; }
  virtual bool jacobian(double /*t*/, std::span<const double> /*y*/, std::span<double> /*jac*/) {
    return false;
  }
};

struct CvodeOptions {
  enum class Method { kBdf, kAdams };
  Method method = Method::kBdf;  // BDF + dense Newton for stiff systems; Adams + fixed point
  double rel_tol = 1e-8;
  double abs_tol = 1e-10;
  std::vector<double> abs_tol_per_component;  // overrides abs_tol when non-empty
  double max_step = 0.0;                      // 0 = no limit
  double init_step = 0.0;                     // 0 = CVODE's estimate
  long max_num_steps = 500000;
  std::string name = "cvode";  // names the system in error messages
};

struct AdvanceResult {
  double t = 0.0;
  bool root = false;
  std::vector<int> root_directions;  // per root function: +1 rising, -1 falling, 0 none
};

// The SUNDIALS version this build integrates with ("6.4.1"): results can depend on it, so
// caches of integrated results name it in their keys.
std::string sundials_version();

struct CvodeStats {
  long steps = 0, rhs_evals = 0, jac_evals = 0, root_evals = 0, error_test_fails = 0;
};

class Cvode {
 public:
  Cvode(OdeSystem& system, double t0, std::span<const double> y0, CvodeOptions options = {});
  ~Cvode();
  Cvode(const Cvode&) = delete;
  Cvode& operator=(const Cvode&) = delete;

  // Integrates to exactly t_stop, or to the first root before it.
  AdvanceResult advance_to(double t_stop);
  // One internal step towards t_stop (CV_ONE_STEP; never past it); returns the time
  // reached, exactly t_stop when it is reached. Root functions are still checked by CVODE
  // if the system has any; a root stops the step there (the returned time).
  double step(double t_stop);
  // CVODE's interpolating polynomial of the last step at t (within that step).
  void interpolate(double t, std::span<double> y) const;
  // Restarts at (t, y) after a discontinuity.
  void reset(double t, std::span<const double> y);
  void set_max_step(double max_step);
  // The step CVODE tries first after the next reset (0 = its own estimate).
  void set_init_step(double init_step);
  // The step size CVODE last used (0 before the first step).
  double last_step() const;

  double time() const { return t_; }
  std::span<const double> state() const;
  std::span<double> mutable_state();  // edit, then reset(time(), state())
  CvodeStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double t_;
};

}  // namespace skinsim::numerics
