// The zero-skipping dense LU solver (dense_lu.h).
#include "dense_lu.h"

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <new>
#include <utility>
#include <vector>

namespace skinsim::numerics::detail {
namespace {

inline double* dat(N_Vector v) { return NV_DATA_S(v); }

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

SUNLinearSolver make_sparse_skipping_dense_lu(sunindextype n, SUNContext ctx) {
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
