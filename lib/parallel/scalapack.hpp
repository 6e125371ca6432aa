// ScaLAPACK operations on block-cyclic matrices that change their structure:
// Cholesky factorisation of a symmetric positive definite matrix (PDPOTRF), solution with the
// factor (PDPOTRS), and the inverse from the factor (PDPOTRI, e.g. for formal errors).
//
// A matrix that is not positive definite is a returned status naming the failing leading
// minor (ScaLAPACK INFO > 0), not an exception.
#pragma once

#include <optional>
#include <vector>

#include "parallel/block_cyclic.hpp"

namespace graceloop::parallel {

/// The outcome of a Cholesky factorisation.
struct CholeskyResult {
  /// R with N = R^T R (upper triangle); empty when N is not positive definite.
  std::optional<BlockCyclicMatrix<Structure::upper_triangular>> factor;
  /// 1-based order of the leading minor that is not positive definite; 0 on success.
  int failing_minor = 0;
  bool ok() const { return failing_minor == 0; }
};

/// Factors N = R^T R (PDPOTRF, upper). Consumes N (the factor overwrites it).
CholeskyResult cholesky(BlockCyclicMatrix<Structure::symmetric_upper>&& n);

/// Solves N X = B for X given the factor of N (PDPOTRS); B is consumed and returned as X.
/// B must have the factor's block size and rows.
BlockCyclicMatrix<Structure::general> solve(const BlockCyclicMatrix<Structure::upper_triangular>& factor,
                                            BlockCyclicMatrix<Structure::general>&& b);

/// Solves R X = B for X with the upper Cholesky factor R (PDTRTRS); B is consumed and returned
/// as X. With B of independent standard normal columns, X has covariance R^-1 R^-T = N^-1.
BlockCyclicMatrix<Structure::general> triangular_solve(const BlockCyclicMatrix<Structure::upper_triangular>& factor,
                                                       BlockCyclicMatrix<Structure::general>&& b);

/// N^-1 from the factor of N (PDPOTRI); consumes the factor. The result is symmetric
/// (upper triangle stored).
BlockCyclicMatrix<Structure::symmetric_upper> inverse(BlockCyclicMatrix<Structure::upper_triangular>&& factor);

/// The diagonal of a distributed square matrix, on every process of comm.
template <Structure S>
std::vector<double> diagonal(const BlockCyclicMatrix<S>& m, const Comm& comm);

/// Same, from layout and local storage.
std::vector<double> diagonal_local(const Layout& layout, const double* local, const Comm& comm);

template <Structure S>
std::vector<double> diagonal(const BlockCyclicMatrix<S>& m, const Comm& comm) {
  return diagonal_local(m.layout(), m.data(), comm);
}

}  // namespace graceloop::parallel
