// RAII ownership of the SUNDIALS objects behind skinsim::numerics::Cvode.
#include "skinsim/numerics/cvode.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>
#include <sunnonlinsol/sunnonlinsol_newton.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <limits>
#include <sstream>

#include "dense_lu.h"
#include "skinsim/core/error.h"

// Written against SUNDIALS 6: SUNContext_Create takes a void* communicator, and the 6.x
// linear-solver ops table is what dense_lu.cpp fills (SUNDIALS 7 changed both).
static_assert(SUNDIALS_VERSION_MAJOR == 6, "skinsim's numerics need SUNDIALS 6.x");

namespace skinsim::numerics {
namespace {

struct ContextDeleter {
  void operator()(SUNContext c) const { SUNContext_Free(&c); }
};
struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct LinSolDeleter {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct NonlinSolDeleter {
  void operator()(SUNNonlinearSolver s) const { SUNNonlinSolFree(s); }
};
struct CvodeMemDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};

using ContextPtr = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using VectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using MatrixPtr = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using LinSolPtr = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinSolDeleter>;
using NonlinSolPtr = std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, NonlinSolDeleter>;
using CvodeMemPtr = std::unique_ptr<void, CvodeMemDeleter>;

std::string describe_state(const double* y, std::size_t n) {
  std::ostringstream os;
  os << "y = [";
  for (std::size_t i = 0; i < n && i < 16; ++i) os << (i ? ", " : "") << y[i];
  if (n > 16) os << ", ...";
  os << "]";
  return os.str();
}

}  // namespace

struct Cvode::Impl {
  OdeSystem& system;
  CvodeOptions options;
  std::size_t n;
  ContextPtr context;
  VectorPtr y;
  VectorPtr abstol;
  VectorPtr dky;  // dense-output buffer for interpolate()
  MatrixPtr matrix;
  LinSolPtr linsol;
  NonlinSolPtr nonlinsol;
  CvodeMemPtr mem;
  // The stop time CVODE holds for step() (NaN = none known: CVODE clears it when reached,
  // advance_to() and reset() set or may clear it), so step() sets it only when it changes.
  double step_tstop = std::numeric_limits<double>::quiet_NaN();
  std::exception_ptr callback_error;  // an exception from rhs/roots, rethrown after CVode
  std::vector<int> root_info;
  std::string last_message;  // CVODE's own words for the last error, kept off stderr

  Impl(OdeSystem& s, CvodeOptions o) : system(s), options(std::move(o)), n(s.size()) {}

  // Throws NumericalError when a SUNDIALS call did not succeed.
  void check(int flag, const char* call, double t) const {
    if (flag >= 0) [[likely]]
      return;
    fail(flag, call, t);
  }
  [[noreturn]] __attribute__((noinline)) void fail(int flag, const char* call, double t) const {
    char* name = CVodeGetReturnFlagName(flag);  // malloc'd by SUNDIALS
    const std::string flag_name = name ? name : "?";
    std::free(name);
    std::string detail = std::string(call) + " returned " + flag_name + " (" +
                         std::to_string(flag) + "): " + last_message + "; " +
                         describe_state(y ? N_VGetArrayPointer(y.get()) : nullptr, y ? n : 0);
    throw NumericalError(options.name, t, detail);
  }
  template <class P>
  void check_alloc(const P& p, const char* what) const {
    if (!p) throw NumericalError(options.name, 0.0, std::string("could not allocate ") + what);
  }

  static int rhs_cb(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    try {
      double* yd = NV_DATA_S(ydot);
      self->system.rhs(t, {NV_DATA_S(y), self->n}, {yd, self->n});
      for (std::size_t i = 0; i < self->n; ++i)
        if (!std::isfinite(yd[i])) return 1;  // recoverable: retry smaller
      return 0;
    } catch (...) {
      self->callback_error = std::current_exception();
      return -1;
    }
  }
  static int jac_cb(sunrealtype t, N_Vector y, N_Vector, SUNMatrix jac, void* user, N_Vector,
                    N_Vector, N_Vector) {
    auto* self = static_cast<Impl*>(user);
    try {
      SUNMatZero(jac);
      const bool ok =
          self->system.jacobian(t, {NV_DATA_S(y), self->n}, {SM_DATA_D(jac), self->n * self->n});
      return ok ? 0 : 1;
    } catch (...) {
      self->callback_error = std::current_exception();
      return -1;
    }
  }
  static void error_cb(int, const char*, const char* function, char* msg, void* user) {
    static_cast<Impl*>(user)->last_message = std::string(function) + ": " + msg;
  }
  static int root_cb(sunrealtype t, N_Vector y, sunrealtype* g, void* user) {
    auto* self = static_cast<Impl*>(user);
    try {
      self->system.roots(t, {NV_DATA_S(y), self->n}, {g, self->system.num_roots()});
      return 0;
    } catch (...) {
      self->callback_error = std::current_exception();
      return -1;
    }
  }
};

Cvode::Cvode(OdeSystem& system, double t0, std::span<const double> y0, CvodeOptions options)
    : impl_(std::make_unique<Impl>(system, std::move(options))), t_(t0) {
  Impl& m = *impl_;
  if (y0.size() != m.n)
    throw NumericalError(m.options.name, t0, "initial state has the wrong size");
  SUNContext ctx = nullptr;
  m.check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create", t0);
  m.context.reset(ctx);
  m.y.reset(N_VNew_Serial(static_cast<sunindextype>(m.n), ctx));
  m.check_alloc(m.y, "state vector");
  std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(m.y.get()));

  const bool bdf = m.options.method == CvodeOptions::Method::kBdf;
  m.mem.reset(CVodeCreate(bdf ? CV_BDF : CV_ADAMS, ctx));
  m.check_alloc(m.mem, "CVODE memory");
  void* mem = m.mem.get();
  m.check(CVodeInit(mem, &Impl::rhs_cb, t0, m.y.get()), "CVodeInit", t0);
  m.check(CVodeSetUserData(mem, &m), "CVodeSetUserData", t0);
  m.check(CVodeSetErrHandlerFn(mem, &Impl::error_cb, &m), "CVodeSetErrHandlerFn", t0);
  if (!m.options.abs_tol_per_component.empty()) {
    if (m.options.abs_tol_per_component.size() != m.n)
      throw NumericalError(m.options.name, t0, "per-component tolerance has the wrong size");
    m.abstol.reset(N_VNew_Serial(static_cast<sunindextype>(m.n), ctx));
    m.check_alloc(m.abstol, "tolerance vector");
    std::copy(m.options.abs_tol_per_component.begin(), m.options.abs_tol_per_component.end(),
              N_VGetArrayPointer(m.abstol.get()));
    m.check(CVodeSVtolerances(mem, m.options.rel_tol, m.abstol.get()), "CVodeSVtolerances", t0);
  } else {
    m.check(CVodeSStolerances(mem, m.options.rel_tol, m.options.abs_tol), "CVodeSStolerances", t0);
  }
  if (bdf) {
    m.matrix.reset(
        SUNDenseMatrix(static_cast<sunindextype>(m.n), static_cast<sunindextype>(m.n), ctx));
    m.check_alloc(m.matrix, "dense matrix");
    m.linsol.reset(detail::make_sparse_skipping_dense_lu(static_cast<sunindextype>(m.n), ctx));
    m.check_alloc(m.linsol, "dense linear solver");
    m.check(CVodeSetLinearSolver(mem, m.linsol.get(), m.matrix.get()), "CVodeSetLinearSolver", t0);
    m.nonlinsol.reset(SUNNonlinSol_Newton(m.y.get(), ctx));
    m.check_alloc(m.nonlinsol, "Newton solver");
    m.check(CVodeSetNonlinearSolver(mem, m.nonlinsol.get()), "CVodeSetNonlinearSolver", t0);
    if (system.has_jacobian()) m.check(CVodeSetJacFn(mem, &Impl::jac_cb), "CVodeSetJacFn", t0);
  } else {
    m.nonlinsol.reset(SUNNonlinSol_FixedPoint(m.y.get(), 0, ctx));
    m.check_alloc(m.nonlinsol, "fixed-point solver");
    m.check(CVodeSetNonlinearSolver(mem, m.nonlinsol.get()), "CVodeSetNonlinearSolver", t0);
  }
  m.check(CVodeSetMaxNumSteps(mem, m.options.max_num_steps), "CVodeSetMaxNumSteps", t0);
  if (m.options.max_step > 0)
    m.check(CVodeSetMaxStep(mem, m.options.max_step), "CVodeSetMaxStep", t0);
  if (m.options.init_step > 0)
    m.check(CVodeSetInitStep(mem, m.options.init_step), "CVodeSetInitStep", t0);
  const int nroots = static_cast<int>(system.num_roots());
  if (nroots > 0) {
    m.check(CVodeRootInit(mem, nroots, &Impl::root_cb), "CVodeRootInit", t0);
    m.root_info.assign(static_cast<std::size_t>(nroots), 0);
  }
}

Cvode::~Cvode() = default;

std::string sundials_version() { return SUNDIALS_VERSION; }

AdvanceResult Cvode::advance_to(double t_stop) {
  Impl& m = *impl_;
  AdvanceResult result;
  result.t = t_;
  if (!(t_stop >= t_))
    throw NumericalError(m.options.name, t_,
                         "advance_to a time in the past: " + std::to_string(t_stop));
  // CVODE refuses an interval below its round-off floor; nothing can change over it.
  const double floor = 4.0 * 2.2e-16 * std::max({std::abs(t_), std::abs(t_stop), 1e-300});
  if (t_stop - t_ <= floor) {
    t_ = t_stop;
    result.t = t_stop;
    return result;
  }
  void* mem = m.mem.get();
  m.step_tstop = std::numeric_limits<double>::quiet_NaN();
  m.check(CVodeSetStopTime(mem, t_stop), "CVodeSetStopTime", t_);
  sunrealtype t_reached = t_;
  const int flag = CVode(mem, t_stop, m.y.get(), &t_reached, CV_NORMAL);
  if (m.callback_error) {
    auto e = m.callback_error;
    m.callback_error = nullptr;
    std::rethrow_exception(e);
  }
  m.check(flag, "CVode", t_reached);
  t_ = t_reached;
  result.t = t_reached;
  if (flag == CV_ROOT_RETURN) {
    result.root = true;
    m.check(CVodeGetRootInfo(mem, m.root_info.data()), "CVodeGetRootInfo", t_);
    result.root_directions = m.root_info;
  } else {
    t_ = t_stop;  // CV_TSTOP_RETURN lands on t_stop exactly
    result.t = t_stop;
  }
  return result;
}

double Cvode::step(double t_stop) {
  Impl& m = *impl_;
  if (!(t_stop >= t_))
    throw NumericalError(m.options.name, t_,
                         "step to a time in the past: " + std::to_string(t_stop));
  // As in advance_to: nothing changes over an interval below the round-off floor.
  const double floor = 4.0 * 2.2e-16 * std::max({std::abs(t_), std::abs(t_stop), 1e-300});
  if (t_stop - t_ <= floor) return t_ = t_stop;
  void* mem = m.mem.get();
  if (!(m.step_tstop == t_stop)) {
    m.check(CVodeSetStopTime(mem, t_stop), "CVodeSetStopTime", t_);
    m.step_tstop = t_stop;
  }
  sunrealtype t_reached = t_;
  const int flag = CVode(mem, t_stop, m.y.get(), &t_reached, CV_ONE_STEP);
  if (flag != CV_SUCCESS) m.step_tstop = std::numeric_limits<double>::quiet_NaN();
  if (m.callback_error) {
    auto e = m.callback_error;
    m.callback_error = nullptr;
    std::rethrow_exception(e);
  }
  m.check(flag, "CVode", t_reached);
  t_ = flag == CV_TSTOP_RETURN ? t_stop : t_reached;
  return t_;
}

void Cvode::interpolate(double t, std::span<double> y) const {
  Impl& m = *impl_;
  if (y.size() != m.n)
    throw NumericalError(m.options.name, t, "interpolate: the output has the wrong size");
  if (!m.dky) {
    m.dky.reset(N_VClone(m.y.get()));
    m.check_alloc(m.dky, "dense-output vector");
  }
  m.check(CVodeGetDky(m.mem.get(), t, 0, m.dky.get()), "CVodeGetDky", t);
  const double* d = N_VGetArrayPointer(m.dky.get());
  std::copy(d, d + m.n, y.begin());
}

void Cvode::reset(double t, std::span<const double> y) {
  Impl& m = *impl_;
  if (y.data() != N_VGetArrayPointer(m.y.get()))
    std::copy(y.begin(), y.end(), N_VGetArrayPointer(m.y.get()));
  m.step_tstop = std::numeric_limits<double>::quiet_NaN();
  m.check(CVodeReInit(m.mem.get(), t, m.y.get()), "CVodeReInit", t);
  t_ = t;
}

void Cvode::set_max_step(double max_step) {
  impl_->check(CVodeSetMaxStep(impl_->mem.get(), max_step), "CVodeSetMaxStep", t_);
}

void Cvode::set_init_step(double init_step) {
  impl_->check(CVodeSetInitStep(impl_->mem.get(), init_step), "CVodeSetInitStep", t_);
}

double Cvode::last_step() const {
  sunrealtype h = 0.0;
  CVodeGetLastStep(impl_->mem.get(), &h);
  return h;
}

std::span<const double> Cvode::state() const {
  return {N_VGetArrayPointer(impl_->y.get()), impl_->n};
}
std::span<double> Cvode::mutable_state() { return {N_VGetArrayPointer(impl_->y.get()), impl_->n}; }

CvodeStats Cvode::stats() const {
  CvodeStats s;
  void* mem = impl_->mem.get();
  CVodeGetNumSteps(mem, &s.steps);
  CVodeGetNumRhsEvals(mem, &s.rhs_evals);
  CVodeGetNumErrTestFails(mem, &s.error_test_fails);
  CVodeGetNumGEvals(mem, &s.root_evals);
  if (impl_->linsol) CVodeGetNumJacEvals(mem, &s.jac_evals);
  return s;
}

}  // namespace skinsim::numerics
