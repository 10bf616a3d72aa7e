// A compiled Newton SUNNonlinearSolver with exactly SUNNonlinSol_Newton's algorithm
// (SUNDIALS 6.x: the same vector operations in the same order, the same retry with a
// fresh Jacobian after a recoverable failure, the same counters), replacing the Debian
// library's unoptimised one for BDF (see fast_serial.h).
#include <cstdlib>
#include <new>

#include "fast_serial.h"

namespace skinsim::numerics::detail {
namespace {

struct NewtonContent {
  SUNNonlinSolSysFn sys = nullptr;
  SUNNonlinSolLSetupFn lsetup = nullptr;
  SUNNonlinSolLSolveFn lsolve = nullptr;
  SUNNonlinSolConvTestFn ctest = nullptr;
  void* ctest_data = nullptr;
  N_Vector delta = nullptr;
  booleantype jcur = SUNFALSE;
  int curiter = 0, maxiters = 3;
  long niters = 0, nconvfails = 0;
};
NewtonContent& nc(SUNNonlinearSolver s) { return *static_cast<NewtonContent*>(s->content); }

SUNNonlinearSolver_Type newton_type(SUNNonlinearSolver) { return SUNNONLINEARSOLVER_ROOTFIND; }
int newton_initialize(SUNNonlinearSolver s) {
  NewtonContent& c = nc(s);
  if (!c.sys || !c.lsolve || !c.ctest) return SUN_NLS_MEM_NULL;
  c.niters = c.nconvfails = 0;
  c.jcur = SUNFALSE;
  return SUN_NLS_SUCCESS;
}
// SUNNonlinSolSolve_Newton: residual into delta, optional linear setup, then iterate
// delta = -F, solve, ycor += delta, convergence test, new residual.
int newton_solve(SUNNonlinearSolver s, N_Vector y0, N_Vector ycor, N_Vector w, realtype tol,
                 booleantype call_lsetup, void* mem) {
  if (!s || !y0 || !ycor || !w || !mem) return SUN_NLS_MEM_NULL;
  NewtonContent& c = nc(s);
  if (!c.sys || !c.lsolve || (call_lsetup && !c.lsetup) || !c.ctest) return SUN_NLS_MEM_NULL;
  N_Vector delta = c.delta;
  booleantype jbad = SUNFALSE;
  c.niters = c.nconvfails = 0;
  int retval = 0;
  for (;;) {
    retval = c.sys(ycor, delta, mem);
    if (retval != SUN_NLS_SUCCESS) break;
    if (call_lsetup) {
      retval = c.lsetup(jbad, &c.jcur, mem);
      if (retval != SUN_NLS_SUCCESS) break;
    }
    c.curiter = 0;
    for (;;) {
      ++c.niters;
      N_VScale(-1.0, delta, delta);
      retval = c.lsolve(delta, mem);
      if (retval != SUN_NLS_SUCCESS) break;
      N_VLinearSum(1.0, ycor, 1.0, delta, ycor);
      retval = c.ctest(s, ycor, delta, tol, w, c.ctest_data);
      if (retval == SUN_NLS_SUCCESS) {
        c.jcur = SUNFALSE;
        return SUN_NLS_SUCCESS;
      }
      if (retval != SUN_NLS_CONTINUE) break;
      if (++c.curiter >= c.maxiters) {
        retval = SUN_NLS_CONV_RECVR;
        break;
      }
      retval = c.sys(ycor, delta, mem);
      if (retval != SUN_NLS_SUCCESS) break;
    }
    // A recoverable failure with a Jacobian that may be stale: retry with a fresh one.
    if (retval > 0 && !c.jcur && c.lsetup) {
      ++c.nconvfails;
      call_lsetup = SUNTRUE;
      jbad = SUNTRUE;
      N_VConst(0.0, ycor);
      continue;
    }
    break;
  }
  ++c.nconvfails;
  return retval;
}
int newton_free(SUNNonlinearSolver s) {
  if (!s) return SUN_NLS_SUCCESS;
  if (s->content) {
    if (nc(s).delta) N_VDestroy(nc(s).delta);
    delete &nc(s);
    s->content = nullptr;
  }
  SUNNonlinSolFreeEmpty(s);
  return SUN_NLS_SUCCESS;
}
int newton_set_sys(SUNNonlinearSolver s, SUNNonlinSolSysFn f) {
  if (!f) return SUN_NLS_ILL_INPUT;
  nc(s).sys = f;
  return SUN_NLS_SUCCESS;
}
int newton_set_lsetup(SUNNonlinearSolver s, SUNNonlinSolLSetupFn f) {
  nc(s).lsetup = f;
  return SUN_NLS_SUCCESS;
}
int newton_set_lsolve(SUNNonlinearSolver s, SUNNonlinSolLSolveFn f) {
  if (!f) return SUN_NLS_ILL_INPUT;
  nc(s).lsolve = f;
  return SUN_NLS_SUCCESS;
}
int newton_set_ctest(SUNNonlinearSolver s, SUNNonlinSolConvTestFn f, void* data) {
  if (!f) return SUN_NLS_ILL_INPUT;
  nc(s).ctest = f;
  nc(s).ctest_data = data;
  return SUN_NLS_SUCCESS;
}
int newton_set_maxiters(SUNNonlinearSolver s, int m) {
  if (m < 1) return SUN_NLS_ILL_INPUT;
  nc(s).maxiters = m;
  return SUN_NLS_SUCCESS;
}
int newton_num_iters(SUNNonlinearSolver s, long* n) {
  *n = nc(s).niters;
  return SUN_NLS_SUCCESS;
}
int newton_cur_iter(SUNNonlinearSolver s, int* i) {
  *i = nc(s).curiter;
  return SUN_NLS_SUCCESS;
}
int newton_conv_fails(SUNNonlinearSolver s, long* n) {
  *n = nc(s).nconvfails;
  return SUN_NLS_SUCCESS;
}

}  // namespace

SUNNonlinearSolver make_fast_newton_solver(N_Vector y, SUNContext ctx) {
  SUNNonlinearSolver s = SUNNonlinSolNewEmpty(ctx);
  if (!s) return nullptr;
  auto* content = new (std::nothrow) NewtonContent;
  if (!content) {
    SUNNonlinSolFreeEmpty(s);
    return nullptr;
  }
  s->content = content;
  s->ops->gettype = newton_type;
  s->ops->initialize = newton_initialize;
  s->ops->solve = newton_solve;
  s->ops->free = newton_free;
  s->ops->setsysfn = newton_set_sys;
  s->ops->setlsetupfn = newton_set_lsetup;
  s->ops->setlsolvefn = newton_set_lsolve;
  s->ops->setctestfn = newton_set_ctest;
  s->ops->setmaxiters = newton_set_maxiters;
  s->ops->getnumiters = newton_num_iters;
  s->ops->getcuriter = newton_cur_iter;
  s->ops->getnumconvfails = newton_conv_fails;
  content->delta = N_VClone(y);
  if (!content->delta) {
    newton_free(s);
    return nullptr;
  }
  return s;
}

}  // namespace skinsim::numerics::detail
