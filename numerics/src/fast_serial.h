// Compiled-in replacements for the hot SUNDIALS serial-vector, dense-matrix and dense
// linear-solver operations, installed through the public ops tables. The Debian
// SUNDIALS 6.4 libraries are built without optimisation (their serial loops run from the
// stack at -O0), which made these small operations most of CVODE's cost for small
// systems. Every operation reproduces the library's arithmetic order (including the
// special cases of N_VLinearSum and the pivoting of denseGETRF/GETRS), so results are
// bit-for-bit those of the stock implementation.
#pragma once

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_nonlinearsolver.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace skinsim::numerics::detail {

// Replaces the arithmetic ops of a serial vector (clones made by CVODE inherit them).
void install_fast_vector_ops(N_Vector v);
// Replaces zero/copy/scale-add-identity/clone of a dense matrix (clones inherit them).
void install_fast_dense_matrix_ops(SUNMatrix a);
// A dense LU linear solver (partial pivoting, same algorithm as SUNLinSol_Dense) for an
// n x n SUNDenseMatrix; nullptr on allocation failure.
SUNLinearSolver make_fast_dense_solver(sunindextype n, SUNContext ctx);
// A Newton nonlinear solver with SUNNonlinSol_Newton's algorithm (fast_newton.cpp), for
// vectors like y; nullptr on allocation failure.
SUNNonlinearSolver make_fast_newton_solver(N_Vector y, SUNContext ctx);

}  // namespace skinsim::numerics::detail
