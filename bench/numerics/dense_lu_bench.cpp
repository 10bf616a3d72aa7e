// The zero-skipping dense LU that numerics::Cvode uses (numerics/src/dense_lu.h) against
// SUNDIALS' SUNLinSol_Dense from the same (optimised) SUNDIALS build: one Newton-matrix
// factorisation and one solve per iteration, on a 10 x 10 I - gamma J. Arguments:
// solver (0 = SUNLinSol_Dense, 1 = ours) and pattern (0 = the stiff chain of
// receiver_bench's BM_CvodeStepFloor, bidiagonal; 1 = 30 % random fill; 2 = full).
#include <benchmark/benchmark.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <random>

#include "../../numerics/src/dense_lu.h"

namespace {

constexpr sunindextype kN = 10;

void fill(SUNMatrix a, int pattern) {
  std::mt19937 g(5);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  std::bernoulli_distribution keep(0.3);
  SUNMatZero(a);
  for (sunindextype j = 0; j < kN; ++j)
    for (sunindextype i = 0; i < kN; ++i) {
      const bool on = pattern == 2 || i == j || (pattern == 0 ? i == j + 1 : keep(g));
      if (on) SM_ELEMENT_D(a, i, j) = u(g);
    }
  SUNMatScaleAddI(-0.37, a);
}

void BM_DenseLu(benchmark::State& state) {
  SUNContext ctx = nullptr;
  SUNContext_Create(nullptr, &ctx);
  SUNMatrix jac = SUNDenseMatrix(kN, kN, ctx), a = SUNDenseMatrix(kN, kN, ctx);
  fill(jac, static_cast<int>(state.range(1)));
  N_Vector b = N_VNew_Serial(kN, ctx), x = N_VNew_Serial(kN, ctx);
  N_VConst(1.0, b);
  SUNLinearSolver ls = state.range(0) == 0
                           ? SUNLinSol_Dense(b, a, ctx)
                           : skinsim::numerics::detail::make_sparse_skipping_dense_lu(kN, ctx);
  for (auto _ : state) {
    SUNMatCopy(jac, a);  // factored in place
    if (SUNLinSolSetup(ls, a) != 0 || SUNLinSolSolve(ls, a, x, b, 0.0) != 0)
      state.SkipWithError("LU failed");
    benchmark::DoNotOptimize(NV_DATA_S(x)[0]);
  }
  SUNLinSolFree(ls);
  N_VDestroy(b);
  N_VDestroy(x);
  SUNMatDestroy(a);
  SUNMatDestroy(jac);
  SUNContext_Free(&ctx);
}
BENCHMARK(BM_DenseLu)->ArgsProduct({{0, 1}, {0, 1, 2}})->ArgNames({"ours", "pattern"});

}  // namespace
