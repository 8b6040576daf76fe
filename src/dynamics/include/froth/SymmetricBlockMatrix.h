// froth dynamics — the Baraff–Witkin matrix as 3×3 blocks, upper half only,
// and its preconditioned conjugate gradients.
//
// The solve is bound by memory traffic: Eigen's scalar CSR with both halves
// reads 12 bytes per entry (value and column) of 9 (n + 2 contacts) entries
// per iteration; the upper blocks read 76 bytes per block of n + contacts
// blocks, 2.4 times less.  Same algorithm as Eigen's ConjugateGradient
// (same stopping rule: |r| <= tol |b|, same iteration count up to round-off),
// with the block-Jacobi or Jacobi preconditioner.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "froth/Types.h"

namespace froth {

typedef Eigen::Matrix<Scalar, Eigen::Dynamic, 1> Vector;

struct SolveReport
{
    int iterations = 0;
    Scalar error = 0; ///< relative residual reached
    bool converged = false;
    bool preconditionerFailed = false; ///< IC broke down; block-Jacobi used
};

struct SymmetricBlockMatrix
{
    // Block row i holds blocks rowStart[i] .. rowStart[i + 1] - 1, the
    // diagonal block first, then the blocks (i, col[k]) with col[k] > i.
    std::vector<std::int32_t> rowStart;
    std::vector<std::int32_t> col;
    std::vector<double> val; // 9 per block, row-major

    std::size_t blockRows() const { return rowStart.empty() ? 0 : rowStart.size() - 1; }

    /// y = A x; returns x . y (the product CG needs next).
    double multiply(const double* x, double* y) const;
};

/// Inverse of each diagonal block (blockJacobi) or of its diagonal (jacobi),
/// 9 values per block row; a singular block falls back to its diagonal, a
/// zero diagonal entry to 1 (as Eigen's DiagonalPreconditioner).
std::vector<double> blockJacobiInverse(const SymmetricBlockMatrix& A, bool diagonalOnly);

/// PCG from dv (the guess when warm, else zero) to |b - A dv| <= tol |b|.
SolveReport conjugateGradient(const SymmetricBlockMatrix& A, const std::vector<double>& Minv, const Vector& b,
                              Scalar tolerance, int maxIterations, Vector& dv);

} // namespace froth
