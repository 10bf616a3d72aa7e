// Optimised serial-vector / dense-matrix / dense-LU operations with the stock SUNDIALS
// arithmetic (see fast_serial.h).
#include "fast_serial.h"

#include <sundials/sundials_math.h>
#include <sundials/sundials_nonlinearsolver.h>

#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

// Element-wise loops: every z[i] depends only on x[i], y[i] (z may be x or y itself), so
// there is no loop-carried dependence; saying so lets the compiler vectorise them without
// run-time overlap checks, which cost as much as the loop for CVODE's short vectors.
#if defined(__clang__)
#define SKINSIM_IVDEP _Pragma("clang loop vectorize(assume_safety)")
#elif defined(__GNUC__)
#define SKINSIM_IVDEP _Pragma("GCC ivdep")
#else
#define SKINSIM_IVDEP
#endif
// The hottest loops also get an AVX2 clone, picked at load time on CPUs that have it
// (GCC on x86-64 only). AVX2 without FMA: the same IEEE operations element by element,
// so the results are bit-identical to the SSE2 / stock code.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define SKINSIM_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SKINSIM_CLONES
#endif

namespace skinsim::numerics::detail {
namespace {

inline sunindextype len(N_Vector v) { return NV_LENGTH_S(v); }
inline double* dat(N_Vector v) { return NV_DATA_S(v); }

// z = a x + b y with N_VLinearSum_Serial's special cases (same rounding in each).
SKINSIM_CLONES void linear_sum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
  const sunindextype n = len(x);
  const double *xd = dat(x), *yd = dat(y);
  double* zd = dat(z);
  auto axpy = [n](double c, const double* s, double* d) {  // d += c s
    if (c == 1.0) SKINSIM_IVDEP
    for (sunindextype i = 0; i < n; ++i) d[i] += s[i];
    else if (c == -1.0) SKINSIM_IVDEP for (sunindextype i = 0; i < n; ++i) d[i] -= s[i];
    else SKINSIM_IVDEP for (sunindextype i = 0; i < n; ++i) d[i] += c * s[i];
  };
  if (b == 1.0 && z == y) return axpy(a, xd, zd);
  if (a == 1.0 && z == x) return axpy(b, yd, zd);
  if (a == 1.0 && b == 1.0) {
    SKINSIM_IVDEP
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] + yd[i];
    return;
  }
  if ((a == 1.0 && b == -1.0) || (a == -1.0 && b == 1.0)) {
    const double* p = a == 1.0 ? xd : yd;  // the +1 operand
    const double* m = a == 1.0 ? yd : xd;
    SKINSIM_IVDEP
    for (sunindextype i = 0; i < n; ++i) zd[i] = p[i] - m[i];
    return;
  }
  if (a == 1.0 || b == 1.0) {  // VLin1: c v1 + v2
    const bool ta = a == 1.0;
    const double c = ta ? b : a;
    const double *v1 = ta ? yd : xd, *v2 = ta ? xd : yd;
    SKINSIM_IVDEP
    for (sunindextype i = 0; i < n; ++i) zd[i] = (c * v1[i]) + v2[i];
    return;
  }
  if (a == -1.0 || b == -1.0) {  // VLin2: c v1 - v2
    const bool ta = a == -1.0;
    const double c = ta ? b : a;
    const double *v1 = ta ? yd : xd, *v2 = ta ? xd : yd;
    SKINSIM_IVDEP
    for (sunindextype i = 0; i < n; ++i) zd[i] = (c * v1[i]) - v2[i];
    return;
  }
  if (a == b) {
    SKINSIM_IVDEP
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
    return;
  }
  if (a == -b) {
    SKINSIM_IVDEP
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
    return;
  }
  SKINSIM_IVDEP
  for (sunindextype i = 0; i < n; ++i) zd[i] = (a * xd[i]) + (b * yd[i]);
}

void vconst(double c, N_Vector z) {
  double* zd = dat(z);
  SKINSIM_IVDEP
  for (sunindextype i = 0, n = len(z); i < n; ++i) zd[i] = c;
}
void prod(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = dat(x), *yd = dat(y);
  double* zd = dat(z);
  SKINSIM_IVDEP
  for (sunindextype i = 0, n = len(x); i < n; ++i) zd[i] = xd[i] * yd[i];
}
void vdiv(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = dat(x), *yd = dat(y);
  double* zd = dat(z);
  SKINSIM_IVDEP
  for (sunindextype i = 0, n = len(x); i < n; ++i) zd[i] = xd[i] / yd[i];
}
// z = c x (copy, negation and in-place scaling give the same bits as c * x).
SKINSIM_CLONES void scale(double c, N_Vector x, N_Vector z) {
  const double* xd = dat(x);
  double* zd = dat(z);
  SKINSIM_IVDEP
  for (sunindextype i = 0, n = len(x); i < n; ++i) zd[i] = c * xd[i];
}
void vabs(N_Vector x, N_Vector z) {
  const double* xd = dat(x);
  double* zd = dat(z);
  SKINSIM_IVDEP
  for (sunindextype i = 0, n = len(x); i < n; ++i) zd[i] = std::abs(xd[i]);
}
void inv(N_Vector x, N_Vector z) {
  const double* xd = dat(x);
  double* zd = dat(z);
  SKINSIM_IVDEP
  for (sunindextype i = 0, n = len(x); i < n; ++i) zd[i] = 1.0 / xd[i];
}
void add_const(N_Vector x, double b, N_Vector z) {
  const double* xd = dat(x);
  double* zd = dat(z);
  SKINSIM_IVDEP
  for (sunindextype i = 0, n = len(x); i < n; ++i) zd[i] = xd[i] + b;
}
double dot(N_Vector x, N_Vector y) {
  const double *xd = dat(x), *yd = dat(y);
  double s = 0.0;
  for (sunindextype i = 0, n = len(x); i < n; ++i) s += xd[i] * yd[i];
  return s;
}
double max_norm(N_Vector x) {
  const double* xd = dat(x);
  double m = 0.0;
  for (sunindextype i = 0, n = len(x); i < n; ++i)
    if (std::abs(xd[i]) > m) m = std::abs(xd[i]);
  return m;
}
double wsqrsum(N_Vector x, N_Vector w) {
  const double *xd = dat(x), *wd = dat(w);
  double s = 0.0;
  for (sunindextype i = 0, n = len(x); i < n; ++i) {
    const double p = xd[i] * wd[i];
    s += p * p;
  }
  return s;
}
double wrms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(wsqrsum(x, w) / static_cast<double>(len(x)));
}
double wsqrsum_mask(N_Vector x, N_Vector w, N_Vector id) {
  const double *xd = dat(x), *wd = dat(w), *idd = dat(id);
  double s = 0.0;
  for (sunindextype i = 0, n = len(x); i < n; ++i)
    if (idd[i] > 0.0) {
      const double p = xd[i] * wd[i];
      s += p * p;
    }
  return s;
}
double wrms_norm_mask(N_Vector x, N_Vector w, N_Vector id) {
  return std::sqrt(wsqrsum_mask(x, w, id) / static_cast<double>(len(x)));
}
double vmin(N_Vector x) {
  const double* xd = dat(x);
  double m = xd[0];
  for (sunindextype i = 1, n = len(x); i < n; ++i)
    if (xd[i] < m) m = xd[i];
  return m;
}
void compare(double c, N_Vector x, N_Vector z) {
  const double* xd = dat(x);
  double* zd = dat(z);
  SKINSIM_IVDEP
  for (sunindextype i = 0, n = len(x); i < n; ++i) zd[i] = std::abs(xd[i]) >= c ? 1.0 : 0.0;
}
booleantype inv_test(N_Vector x, N_Vector z) {
  const double* xd = dat(x);
  double* zd = dat(z);
  booleantype ok = SUNTRUE;
  for (sunindextype i = 0, n = len(x); i < n; ++i) {
    if (xd[i] == 0.0)
      ok = SUNFALSE;
    else
      zd[i] = 1.0 / xd[i];
  }
  return ok;
}
// z = sum c_i X_i, vector by vector like the stock fallback (scale, then axpy each).
SKINSIM_CLONES int linear_combination(int nvec, realtype* c, N_Vector* X, N_Vector z) {
  const sunindextype n = len(z);
  double* zd = dat(z);
  const double* x0 = dat(X[0]);
  SKINSIM_IVDEP
  for (sunindextype j = 0; j < n; ++j) zd[j] = c[0] * x0[j];
  for (int i = 1; i < nvec; ++i) {
    const double* xd = dat(X[i]);
    SKINSIM_IVDEP
    for (sunindextype j = 0; j < n; ++j) zd[j] += c[i] * xd[j];
  }
  return 0;
}
// Z_i = a_i x + Y_i.
SKINSIM_CLONES int scale_add_multi(int nvec, realtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  const sunindextype n = len(x);
  const double* xd = dat(x);
  for (int i = 0; i < nvec; ++i) {
    const double* yd = dat(Y[i]);
    double* zd = dat(Z[i]);
    SKINSIM_IVDEP
    for (sunindextype j = 0; j < n; ++j) zd[j] = a[i] * xd[j] + yd[j];
  }
  return 0;
}

// Dense matrix ops (column-major data, SM_LDATA_D entries).
int mat_zero(SUNMatrix a) {
  double* d = SM_DATA_D(a);
  SKINSIM_IVDEP
  for (sunindextype i = 0, n = SM_LDATA_D(a); i < n; ++i) d[i] = 0.0;
  return 0;
}
int mat_copy(SUNMatrix a, SUNMatrix b) {
  if (SM_ROWS_D(a) != SM_ROWS_D(b) || SM_COLUMNS_D(a) != SM_COLUMNS_D(b)) return SUNMAT_ILL_INPUT;
  const double* s = SM_DATA_D(a);
  double* d = SM_DATA_D(b);
  SKINSIM_IVDEP
  for (sunindextype i = 0, n = SM_LDATA_D(a); i < n; ++i) d[i] = s[i];
  return 0;
}
// A = c A + I.
int mat_scale_add_identity(realtype c, SUNMatrix a) {
  const sunindextype m = SM_ROWS_D(a), n = SM_COLUMNS_D(a);
  for (sunindextype j = 0; j < n; ++j) {
    double* col = SM_COLUMN_D(a, j);
    for (sunindextype i = 0; i < m; ++i) col[i] *= c;
    if (j < m) col[j] += 1.0;
  }
  return 0;
}
SUNMatrix mat_clone(SUNMatrix a) {
  SUNMatrix b = SUNDenseMatrix(SM_ROWS_D(a), SM_COLUMNS_D(a), a->sunctx);
  if (b) install_fast_dense_matrix_ops(b);
  return b;
}

// The dense LU solver: pivots in its content; factors the matrix in place.
// LINPACK-style storage: a row interchange at step k swaps only the trailing columns
// k..n-1 and the solve applies the interchanges one by one between the elimination steps.
// This performs exactly the floating-point operations of denseGETRF/GETRS in the same
// order (the interchanges only relabel positions), so the solution is bit-identical, but
// the nonzero pattern of each L column and U row is known when it is computed: setup and
// solve skip the updates whose multiplier is exactly zero (r - 0 * x = r, unchanged).
struct LuContent {
  std::vector<sunindextype> pivots;
  std::vector<sunindextype> l_rows, l_start;  // column k of L: l_rows[l_start[k] .. l_start[k+1])
  std::vector<sunindextype> u_cols, u_start;  // row k of U right of the diagonal, ascending
  sunindextype last_flag = 0;
};
LuContent& lu(SUNLinearSolver s) { return *static_cast<LuContent*>(s->content); }

SUNLinearSolver_Type lu_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID lu_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int lu_initialize(SUNLinearSolver s) {
  lu(s).last_flag = 0;
  return SUNLS_SUCCESS;
}
// denseGETRF's pivoting (largest |a(i,k)|, first on ties) and elimination (zero a(k,j)
// columns skipped); multipliers stored below the diagonal in the row order of step k.
int lu_setup(SUNLinearSolver s, SUNMatrix a) {
  LuContent& c = lu(s);
  const sunindextype m = SM_ROWS_D(a), n = SM_COLUMNS_D(a);
  double** col = SM_COLS_D(a);
  sunindextype* p = c.pivots.data();
  sunindextype *lr = c.l_rows.data(), *uc = c.u_cols.data();  // sized n * n: no allocation
  sunindextype nl = 0, nu = 0;
  for (sunindextype k = 0; k < n; ++k) {
    double* ck = col[k];
    sunindextype l = k;
    for (sunindextype i = k + 1; i < m; ++i)
      if (std::abs(ck[i]) > std::abs(ck[l])) l = i;
    p[k] = l;
    if (ck[l] == 0.0) {
      c.last_flag = k + 1;
      return SUNLS_LUFACT_FAIL;
    }
    if (l != k)
      for (sunindextype j = k; j < n; ++j) std::swap(col[j][l], col[j][k]);
    const double mult = 1.0 / ck[k];
    c.l_start[k] = nl;
    const sunindextype* rows = lr + nl;
    for (sunindextype i = k + 1; i < m; ++i) {
      ck[i] *= mult;
      if (ck[i] != 0.0) lr[nl++] = i;
    }
    const sunindextype nr = nl - c.l_start[k];
    c.u_start[k] = nu;
    for (sunindextype j = k + 1; j < n; ++j) {
      double* cj = col[j];
      const double akj = cj[k];
      if (akj == 0.0) continue;
      uc[nu++] = j;
      for (sunindextype q = 0; q < nr; ++q) cj[rows[q]] -= akj * ck[rows[q]];
    }
  }
  c.l_start[n] = nl;
  c.u_start[n] = nu;
  c.last_flag = 0;
  return SUNLS_SUCCESS;
}
// denseGETRS on x = b: forward elimination with the interchanges applied step by step,
// then back substitution row by row (each row's updates in GETRS's descending order).
int lu_solve(SUNLinearSolver s, SUNMatrix a, N_Vector x, N_Vector b, realtype) {
  const sunindextype n = SM_COLUMNS_D(a);
  double** col = SM_COLS_D(a);
  const LuContent& c = lu(s);
  const sunindextype* p = c.pivots.data();
  const sunindextype *lr = c.l_rows.data(), *ls = c.l_start.data();
  const sunindextype *uc = c.u_cols.data(), *us = c.u_start.data();
  const double* bd = dat(b);
  double* r = dat(x);
  if (r != bd)
    for (sunindextype i = 0; i < n; ++i) r[i] = bd[i];
  for (sunindextype k = 0; k < n; ++k) {
    if (p[k] != k) std::swap(r[k], r[p[k]]);
    const double* ck = col[k];
    const double rk = r[k];
    for (sunindextype q = ls[k]; q < ls[k + 1]; ++q) r[lr[q]] -= ck[lr[q]] * rk;
  }
  for (sunindextype i = n - 1; i >= 0; --i) {
    double ri = r[i];
    for (sunindextype q = us[i + 1]; q-- > us[i];) ri -= col[uc[q]][i] * r[uc[q]];
    r[i] = ri / col[i][i];
  }
  lu(s).last_flag = 0;
  return SUNLS_SUCCESS;
}
sunindextype lu_last_flag(SUNLinearSolver s) { return lu(s).last_flag; }
int lu_space(SUNLinearSolver s, long* lenrw, long* leniw) {
  *lenrw = 0;
  *leniw = 2 + static_cast<long>(lu(s).pivots.size());
  return SUNLS_SUCCESS;
}
int lu_free(SUNLinearSolver s) {
  if (!s) return SUNLS_SUCCESS;
  delete static_cast<LuContent*>(s->content);
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return SUNLS_SUCCESS;
}

}  // namespace

void install_fast_vector_ops(N_Vector v) {
  N_Vector_Ops o = v->ops;
  o->nvlinearsum = linear_sum;
  o->nvconst = vconst;
  o->nvprod = prod;
  o->nvdiv = vdiv;
  o->nvscale = scale;
  o->nvabs = vabs;
  o->nvinv = inv;
  o->nvaddconst = add_const;
  o->nvdotprod = dot;
  o->nvmaxnorm = max_norm;
  o->nvwrmsnorm = wrms_norm;
  o->nvwrmsnormmask = wrms_norm_mask;
  o->nvmin = vmin;
  o->nvcompare = compare;
  o->nvinvtest = inv_test;
  o->nvwsqrsumlocal = wsqrsum;
  o->nvwsqrsummasklocal = wsqrsum_mask;
  o->nvdotprodlocal = dot;
  o->nvmaxnormlocal = max_norm;
  o->nvminlocal = vmin;
  o->nvinvtestlocal = inv_test;
  o->nvlinearcombination = linear_combination;
  o->nvscaleaddmulti = scale_add_multi;
}

void install_fast_dense_matrix_ops(SUNMatrix a) {
  a->ops->zero = mat_zero;
  a->ops->copy = mat_copy;
  a->ops->scaleaddi = mat_scale_add_identity;
  a->ops->clone = mat_clone;
}

SUNLinearSolver make_fast_dense_solver(sunindextype n, SUNContext ctx) {
  SUNLinearSolver s = SUNLinSolNewEmpty(ctx);
  if (!s) return nullptr;
  auto* content = new (std::nothrow) LuContent;
  if (!content) {
    SUNLinSolFreeEmpty(s);
    return nullptr;
  }
  const auto nn = static_cast<std::size_t>(n);
  content->pivots.assign(nn, 0);
  content->l_rows.assign(nn * nn, 0);
  content->u_cols.assign(nn * nn, 0);
  content->l_start.assign(nn + 1, 0);
  content->u_start.assign(nn + 1, 0);
  s->content = content;
  s->ops->gettype = lu_type;
  s->ops->getid = lu_id;
  s->ops->initialize = lu_initialize;
  s->ops->setup = lu_setup;
  s->ops->solve = lu_solve;
  s->ops->lastflag = lu_last_flag;
  s->ops->space = lu_space;
  s->ops->free = lu_free;
  return s;
}

}  // namespace skinsim::numerics::detail
