// numerics' zero-skipping dense LU (numerics/src/dense_lu.h) against SUNDIALS' own
// SUNLinSol_Dense: the same U factor and bit-identical solutions, on sparse matrices
// (where it skips work) and dense ones, and the same failure on a singular matrix.
#include "../../numerics/src/dense_lu.h"

#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cstring>
#include <random>
#include <vector>

namespace nd = skinsim::numerics::detail;

namespace {

constexpr sunindextype kN = 10;

struct Ctx {
  SUNContext ctx = nullptr;
  Ctx() { SUNContext_Create(nullptr, &ctx); }
  ~Ctx() { SUNContext_Free(&ctx); }
};

// Two serial vectors with the same contents: one for each solver.
struct Pair {
  N_Vector stock, ours;
  Pair(SUNContext c, const std::vector<double>& v)
      : stock(N_VNew_Serial(kN, c)), ours(N_VNew_Serial(kN, c)) {
    std::memcpy(NV_DATA_S(stock), v.data(), sizeof(double) * kN);
    std::memcpy(NV_DATA_S(ours), v.data(), sizeof(double) * kN);
  }
  ~Pair() {
    N_VDestroy(stock);
    N_VDestroy(ours);
  }
  bool same() const {
    return std::memcmp(NV_DATA_S(stock), NV_DATA_S(ours), sizeof(double) * kN) == 0;
  }
};

std::vector<double> random_vector(std::mt19937& g) {
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  std::vector<double> v(kN);
  for (auto& x : v) x = u(g);
  return v;
}

}  // namespace

TEST(DenseLu, MatchesSunLinSolDenseOnSparseAndDenseMatrices) {
  Ctx c;
  std::mt19937 g(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  std::bernoulli_distribution keep(0.3);
  for (int trial = 0; trial < 40; ++trial) {
    const bool sparse = trial % 2 == 0;
    SUNMatrix as = SUNDenseMatrix(kN, kN, c.ctx), af = SUNDenseMatrix(kN, kN, c.ctx);
    for (sunindextype j = 0; j < kN; ++j)
      for (sunindextype i = 0; i < kN; ++i)
        SM_ELEMENT_D(as, i, j) = (!sparse || i == j || keep(g)) ? u(g) : 0.0;
    ASSERT_EQ(SUNMatScaleAddI(-0.37, as), 0);  // I - gamma J, as CVODE forms it
    ASSERT_EQ(SUNMatCopy(as, af), 0);
    Pair b(c.ctx, random_vector(g)), x(c.ctx, random_vector(g));
    SUNLinearSolver ls = SUNLinSol_Dense(b.stock, as, c.ctx);
    SUNLinearSolver lf = nd::make_sparse_skipping_dense_lu(kN, c.ctx);
    ASSERT_EQ(SUNLinSolSetup(ls, as), SUNLinSolSetup(lf, af));
    // U (diagonal and above) has the same values (an exact zero may differ in sign: the
    // stock code subtracts 0 * a from -0.0 where ours skips the update); L keeps
    // LINPACK's row order, so it is checked through the solves, which are bit-identical.
    for (sunindextype j = 0; j < kN; ++j)
      for (sunindextype i = 0; i <= j; ++i)
        EXPECT_EQ(SM_ELEMENT_D(as, i, j), SM_ELEMENT_D(af, i, j)) << i << "," << j;
    for (int rhs = 0; rhs < 3; ++rhs) {
      Pair b2(c.ctx, random_vector(g));
      ASSERT_EQ(SUNLinSolSolve(ls, as, x.stock, rhs == 0 ? b.stock : b2.stock, 0.0), 0);
      ASSERT_EQ(SUNLinSolSolve(lf, af, x.ours, rhs == 0 ? b.ours : b2.ours, 0.0), 0);
      EXPECT_TRUE(x.same()) << "trial " << trial << " rhs " << rhs;
    }
    SUNLinSolFree(ls);
    SUNLinSolFree(lf);
    SUNMatDestroy(as);
    SUNMatDestroy(af);
  }
}

TEST(DenseLu, SingularMatrixIsARecoverableFactorizationFailureLikeTheStockOne) {
  Ctx c;
  SUNMatrix a = SUNDenseMatrix(3, 3, c.ctx);
  SUNMatZero(a);
  SM_ELEMENT_D(a, 0, 0) = 1.0;
  SM_ELEMENT_D(a, 1, 1) = 2.0;  // column 2 all zero
  SUNMatrix b = SUNMatClone(a);
  ASSERT_EQ(SUNMatCopy(a, b), 0);
  N_Vector y = N_VNew_Serial(3, c.ctx);
  SUNLinearSolver ls = SUNLinSol_Dense(y, b, c.ctx);
  SUNLinearSolver lf = nd::make_sparse_skipping_dense_lu(3, c.ctx);
  EXPECT_EQ(SUNLinSolSetup(lf, a), SUNLS_LUFACT_FAIL);
  EXPECT_EQ(SUNLinSolSetup(ls, b), SUNLS_LUFACT_FAIL);
  EXPECT_EQ(SUNLinSolLastFlag(lf), 3);
  EXPECT_EQ(SUNLinSolLastFlag(ls), 3);
  SUNLinSolFree(ls);
  SUNLinSolFree(lf);
  N_VDestroy(y);
  SUNMatDestroy(a);
  SUNMatDestroy(b);
}
