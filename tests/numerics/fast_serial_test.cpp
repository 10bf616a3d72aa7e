// numerics' compiled-in vector / dense-matrix / dense-LU operations against the stock
// SUNDIALS serial, dense-matrix and SUNLinSol_Dense implementations: same bits.
#include "../../numerics/src/fast_serial.h"

#include <gtest/gtest.h>
#include <sunlinsol/sunlinsol_dense.h>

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

// A pair of serial vectors with the same contents: one stock, one with the fast ops.
struct Pair {
  N_Vector stock, fast;
  Pair(SUNContext c, const std::vector<double>& v)
      : stock(N_VNew_Serial(kN, c)), fast(N_VNew_Serial(kN, c)) {
    nd::install_fast_vector_ops(fast);
    std::memcpy(NV_DATA_S(stock), v.data(), sizeof(double) * kN);
    std::memcpy(NV_DATA_S(fast), v.data(), sizeof(double) * kN);
  }
  ~Pair() {
    N_VDestroy(stock);
    N_VDestroy(fast);
  }
  bool same() const {
    return std::memcmp(NV_DATA_S(stock), NV_DATA_S(fast), sizeof(double) * kN) == 0;
  }
};

std::vector<double> random_vector(std::mt19937& g) {
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  std::vector<double> v(kN);
  for (auto& x : v) x = u(g);
  return v;
}

}  // namespace

TEST(FastSerial, LinearSumMatchesStockInEverySpecialCaseAndAliasing) {
  Ctx c;
  std::mt19937 g(7);
  {
    Pair p(c.ctx, random_vector(g));  // the comparison is between two implementations
    ASSERT_NE(p.fast->ops->nvlinearsum, p.stock->ops->nvlinearsum);
    ASSERT_NE(p.fast->ops->nvwrmsnorm, p.stock->ops->nvwrmsnorm);
    N_Vector clone = N_VClone(p.fast);  // CVODE's work vectors are clones
    EXPECT_EQ(clone->ops->nvlinearsum, p.fast->ops->nvlinearsum);
    N_VDestroy(clone);
  }
  const double coeffs[] = {1.0, -1.0, 0.0, 2.5, -2.5, 0.3, 1.0 / 3.0};
  for (double a : coeffs)
    for (double b : coeffs)
      for (int alias = 0; alias < 3; ++alias) {  // z separate, z == x, z == y
        Pair x(c.ctx, random_vector(g)), y(c.ctx, random_vector(g)), z(c.ctx, random_vector(g));
        N_Vector zs = alias == 1 ? x.stock : alias == 2 ? y.stock : z.stock;
        N_Vector zf = alias == 1 ? x.fast : alias == 2 ? y.fast : z.fast;
        N_VLinearSum(a, x.stock, b, y.stock, zs);
        N_VLinearSum(a, x.fast, b, y.fast, zf);
        EXPECT_TRUE(x.same() && y.same() && z.same()) << a << " " << b << " " << alias;
      }
}

TEST(FastSerial, ElementwiseOpsNormsAndFusedOpsMatchStock) {
  Ctx c;
  std::mt19937 g(11);
  Pair x(c.ctx, random_vector(g)), w(c.ctx, random_vector(g)), z(c.ctx, random_vector(g));
  EXPECT_EQ(N_VWrmsNorm(x.stock, w.stock), N_VWrmsNorm(x.fast, w.fast));
  EXPECT_EQ(N_VDotProd(x.stock, w.stock), N_VDotProd(x.fast, w.fast));
  EXPECT_EQ(N_VMaxNorm(x.stock), N_VMaxNorm(x.fast));
  EXPECT_EQ(N_VMin(x.stock), N_VMin(x.fast));
  EXPECT_EQ(N_VWrmsNormMask(x.stock, w.stock, z.stock), N_VWrmsNormMask(x.fast, w.fast, z.fast));
  N_VAbs(x.stock, z.stock);
  N_VAbs(x.fast, z.fast);
  EXPECT_TRUE(z.same());
  N_VInv(w.stock, z.stock);
  N_VInv(w.fast, z.fast);
  EXPECT_TRUE(z.same());
  N_VProd(x.stock, w.stock, z.stock);
  N_VProd(x.fast, w.fast, z.fast);
  EXPECT_TRUE(z.same());
  N_VDiv(x.stock, w.stock, z.stock);
  N_VDiv(x.fast, w.fast, z.fast);
  EXPECT_TRUE(z.same());
  N_VAddConst(x.stock, 0.7, z.stock);
  N_VAddConst(x.fast, 0.7, z.fast);
  EXPECT_TRUE(z.same());
  for (double s : {1.0, -1.0, 0.37}) {
    N_VScale(s, x.stock, z.stock);
    N_VScale(s, x.fast, z.fast);
    EXPECT_TRUE(z.same());
    N_VScale(s, z.stock, z.stock);
    N_VScale(s, z.fast, z.fast);
    EXPECT_TRUE(z.same());
  }
  // Fused: the stock vectors have them disabled, so N_V* runs SUNDIALS' own fallback.
  realtype cs[] = {1.0, -0.4, 2.2, 0.9};
  for (int first_is_z = 0; first_is_z < 2; ++first_is_z) {
    N_Vector xs[] = {first_is_z ? z.stock : x.stock, w.stock, x.stock, w.stock};
    N_Vector xf[] = {first_is_z ? z.fast : x.fast, w.fast, x.fast, w.fast};
    N_VLinearCombination(4, cs, xs, z.stock);
    N_VLinearCombination(4, cs, xf, z.fast);
    EXPECT_TRUE(z.same());
  }
  N_Vector ys[] = {x.stock, w.stock}, yf[] = {x.fast, w.fast};
  N_Vector zs[] = {z.stock, w.stock}, zf[] = {z.fast, w.fast};
  N_VScaleAddMulti(2, cs + 1, x.stock, ys, zs);
  N_VScaleAddMulti(2, cs + 1, x.fast, yf, zf);
  EXPECT_TRUE(z.same() && w.same() && x.same());
}

TEST(FastSerial, DenseLuMatchesSunLinSolDenseOnSparseAndDenseMatrices) {
  Ctx c;
  std::mt19937 g(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  std::bernoulli_distribution keep(0.3);
  for (int trial = 0; trial < 40; ++trial) {
    const bool sparse = trial % 2 == 0;
    SUNMatrix as = SUNDenseMatrix(kN, kN, c.ctx), af = SUNDenseMatrix(kN, kN, c.ctx);
    nd::install_fast_dense_matrix_ops(af);
    for (sunindextype j = 0; j < kN; ++j)
      for (sunindextype i = 0; i < kN; ++i)
        SM_ELEMENT_D(as, i, j) = (!sparse || i == j || keep(g)) ? u(g) : 0.0;
    SUNMatrix saved = SUNMatClone(af);  // as CVODE keeps its Jacobian: clones inherit the ops
    ASSERT_NE(af->ops->scaleaddi, as->ops->scaleaddi);
    ASSERT_EQ(saved->ops->copy, af->ops->copy);
    ASSERT_EQ(SUNMatCopy(as, saved), 0);
    ASSERT_EQ(SUNMatCopy(saved, af), 0);
    ASSERT_EQ(SUNMatScaleAddI(-0.37, as), 0);
    ASSERT_EQ(SUNMatScaleAddI(-0.37, af), 0);
    EXPECT_EQ(std::memcmp(SM_DATA_D(as), SM_DATA_D(af), sizeof(double) * kN * kN), 0);
    Pair b(c.ctx, random_vector(g)), x(c.ctx, random_vector(g));
    SUNLinearSolver ls = SUNLinSol_Dense(b.stock, as, c.ctx);
    SUNLinearSolver lf = nd::make_fast_dense_solver(kN, c.ctx);
    ASSERT_EQ(SUNLinSolSetup(ls, as), SUNLinSolSetup(lf, af));
    // U (diagonal and above) has the same values (an exact zero may differ in sign: the
    // stock code subtracts 0 * a from -0.0 where the fast one skips the update); L keeps
    // LINPACK's row order, so it is checked through the solves, which are bit-identical.
    for (sunindextype j = 0; j < kN; ++j)
      for (sunindextype i = 0; i <= j; ++i)
        EXPECT_EQ(SM_ELEMENT_D(as, i, j), SM_ELEMENT_D(af, i, j)) << i << "," << j;
    for (int rhs = 0; rhs < 3; ++rhs) {
      Pair b2(c.ctx, random_vector(g));
      ASSERT_EQ(SUNLinSolSolve(ls, as, x.stock, rhs == 0 ? b.stock : b2.stock, 0.0), 0);
      ASSERT_EQ(SUNLinSolSolve(lf, af, x.fast, rhs == 0 ? b.fast : b2.fast, 0.0), 0);
      EXPECT_TRUE(x.same()) << "trial " << trial << " rhs " << rhs;
    }
    SUNLinSolFree(ls);
    SUNLinSolFree(lf);
    SUNMatDestroy(as);
    SUNMatDestroy(af);
    SUNMatDestroy(saved);
  }
}

TEST(FastSerial, SingularMatrixIsARecoverableFactorizationFailure) {
  Ctx c;
  SUNMatrix a = SUNDenseMatrix(3, 3, c.ctx);
  nd::install_fast_dense_matrix_ops(a);
  SUNMatZero(a);
  SM_ELEMENT_D(a, 0, 0) = 1.0;
  SM_ELEMENT_D(a, 1, 1) = 2.0;  // column 2 all zero
  SUNLinearSolver lf = nd::make_fast_dense_solver(3, c.ctx);
  EXPECT_EQ(SUNLinSolSetup(lf, a), SUNLS_LUFACT_FAIL);
  EXPECT_EQ(SUNLinSolLastFlag(lf), 3);
  SUNLinSolFree(lf);
  SUNMatDestroy(a);
}
