// Rank-k updates of distributed normal equations with BLAS-3 on the locally owned blocks:
//
//   N += A^T A   (upper triangle only)      add_gram()
//   W += A^T L                               add_cross()
//
// A is k x n (k observations, n unknowns) and is never distributed or communicated: each
// process passes only the columns of A it needs, namely
//   a_rows: k x layout.local_rows, column c = column global_row(c) of A,
//   a_cols: k x layout.local_cols, column c = column global_col(c) of A,
// both column-major with leading dimension k. Blocks below the diagonal are never touched.
// On a 1x1 grid (the process owns every block) the update is one DSYRK of the whole matrix.
// Otherwise the local columns are taken in panels of `panel_cols` (a multiple of nb): the
// owned row blocks above the panel's first diagonal block are a prefix of the local rows
// shared by all its column blocks, updated by one wide DGEMM; then, per column block J of
// the panel, one narrow DGEMM for the owned row blocks between that prefix and J and one
// DSYRK (upper) for the diagonal block. Wide panels run at large-DGEMM speed; one DGEMM
// per nb-wide block (panel_cols = nb) repacks the shared rows for every block.
#pragma once

#include "parallel/block_cyclic.hpp"

namespace graceloop::parallel {

/// N += alpha A^T A on the owned upper-triangle blocks (see the header comment for a_rows/a_cols;
/// a_cols may equal a_rows when the row and column index sets coincide). alpha = -1 removes a
/// Gram term (the elimination of arc parameters, gfr::ArcWeighting).
void add_gram(BlockCyclicMatrix<Structure::symmetric_upper>& n, const double* a_rows, const double* a_cols, int k,
              int panel_cols = 1024, double alpha = 1.0);

/// W += alpha A^T L for W of n x nrhs with N's row distribution; l is k x nrhs column-major.
void add_cross(BlockCyclicMatrix<Structure::general>& w, const double* a_rows, const double* l, int k, double alpha = 1.0);

/// The flops of add_gram for an n x n matrix and k rows (upper triangle with diagonal:
/// k n (n+1)), to report GFLOP/s consistently with DSYRK.
double gram_flops(double n, double k);

}  // namespace graceloop::parallel
