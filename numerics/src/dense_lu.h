// A dense LU SUNLinearSolver for CVODE's Newton matrices that skips exact-zero
// multipliers. SUNLinSol_Dense's denseGETRF / GETRS update every entry below and right of
// each pivot; the receiver circuit's and the arm's matrices (I - gamma J of block-triangular
// Jacobians) are mostly exact zeros there. Measured against the stock solver of an
// optimised SUNDIALS build: 23 % less CPU for the circuit receiver (docs/performance.md),
// which is why it is kept while the other replacements of the -O0 Debian build were not.
// Same pivoting and the same floating-point operations in the same order as the stock
// solver, so solutions are bit-identical (tests/numerics/dense_lu_test.cpp).
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

namespace skinsim::numerics::detail {

// The solver for an n x n SUNDenseMatrix (factored in place); nullptr on allocation failure.
SUNLinearSolver make_sparse_skipping_dense_lu(sunindextype n, SUNContext ctx);

}  // namespace skinsim::numerics::detail
