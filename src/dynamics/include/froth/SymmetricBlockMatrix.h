// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth dynamics — the Baraff–Witkin matrix as 3×3 blocks, upper half only,
// and its preconditioned conjugate gradients.
//
// The solve is bound by memory traffic.  Eigen's scalar CSR with both halves
// reads 12 bytes per entry (value and column) of 9 (n + 2 contacts) entries
// per iteration.  Here every block is symmetric (the pair forces are
// central: their Jacobians are a I + b n n^T; the per-bubble ones are
// Hessians and multiples of I) and stored as its 6 distinct values, an
// off-diagonal one in float with its column: 28 bytes per contact, 7 times
// less than the scalar CSR.  Float is enough for the matrix (not for the
// vectors, which stay double): it only steers the linearised step, the
// forces are in the right-hand side, and its rounding (2^-24 relative) is
// far below the PCG tolerance (doc/method.md §5).  Same algorithm as
// Eigen's ConjugateGradient (same stopping rule: |r| <= tol |b|, same
// iteration count up to round-off), with the block-Jacobi or Jacobi
// preconditioner.
//
// Walls enter as Baraff and Witkin's filter: for the rows in `filters`, the
// operator is S A S + m (I - S) (S = I - P, P the projector on the blocked
// directions), applied around the product; the stored blocks stay those of A.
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
    // Block row i: its diagonal block diag[6 i ..], and the blocks (i, col[k])
    // with col[k] > i for k in rowStart[i] .. rowStart[i + 1] - 1 at
    // off[6 k ..]; every block symmetric, stored as (xx, xy, xz, yy, yz, zz).
    std::vector<std::int32_t> rowStart;
    std::vector<std::int32_t> col;
    std::vector<double> diag;
    std::vector<float> off; // single precision: see the top of this file
    /// A constrained row: S = I - P (symmetric, row-major) and the mass m.
    struct Filter
    {
        std::int32_t row;
        double S[9];
        double m;
    };
    std::vector<Filter> filters;

    std::size_t blockRows() const { return rowStart.empty() ? 0 : rowStart.size() - 1; }
    /// y = A x with the stored blocks (no filter); returns x . y.  An AVX2
    /// kernel where the CPU has it, else multiplyPortable.
    double multiply(const double* x, double* y) const;
    /// The same in plain C++ (the reference for the vector kernel).
    double multiplyPortable(const double* x, double* y) const;
    /// y = (S A S + m (I - S)) x on the filtered rows, A x elsewhere; returns
    /// x . y.  x is changed during the call and restored.
    double multiplyFiltered(double* x, double* y) const;
};

/// A block stored as 6 values, and back (store: the mean of the two halves).
template <class T>
Mat3 symmetricBlock(const T* v)
{
    Mat3 B;
    B << Scalar(v[0]), Scalar(v[1]), Scalar(v[2]), Scalar(v[1]), Scalar(v[3]), Scalar(v[4]), Scalar(v[2]),
        Scalar(v[4]), Scalar(v[5]);
    return B;
}
void storeSymmetric(const Mat3& B, double* v);

/// Inverse of each diagonal block of the operator (blockJacobi) or of its
/// diagonal (jacobi), 6 values per block row; a singular block falls back to
/// its diagonal, a zero diagonal entry to 1 (as Eigen's DiagonalPreconditioner).
std::vector<double> blockJacobiInverse(const SymmetricBlockMatrix& A, bool diagonalOnly);
/// The same into inv (its memory reused from call to call).
void blockJacobiInverse(const SymmetricBlockMatrix& A, bool diagonalOnly, std::vector<double>& inv);

/// The vectors of a PCG solve, kept by a caller that solves every step (at
/// 1M bubbles each is 24 MB: fresh ones cost page faults every solve).
struct PcgWorkspace
{
    Vector r, z, p, q;
};

/// PCG on the operator (filters applied) from dv (the guess when warm, else
/// zero) to |b - A dv| <= tol |b|.
SolveReport conjugateGradient(const SymmetricBlockMatrix& A, const std::vector<double>& Minv, const Vector& b,
                              Scalar tolerance, int maxIterations, Vector& dv);
SolveReport conjugateGradient(const SymmetricBlockMatrix& A, const std::vector<double>& Minv, const Vector& b,
                              Scalar tolerance, int maxIterations, Vector& dv, PcgWorkspace& work);

} // namespace froth
