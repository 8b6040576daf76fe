// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth dynamics — the Baraff–Witkin system of method.md §5,
//     (M - h ∂f/∂v - h^2 ∂f/∂x) Δv = h (f_0 + h (∂f/∂x) v_0),
// on a block sparsity pattern (3×3 blocks on the diagonal and on the
// contacts, upper half: SymmetricBlockMatrix.h) that is built from the
// contact list and filled in place, and its PCG solve with a choice of
// preconditioner and a warm start: Jacobi and block-Jacobi on the blocks
// (symmetric off-diagonal blocks: 4x less memory traffic than a scalar CSR of
// both halves), incomplete Cholesky through Eigen on a CSR copy made for it.
// The unknowns are in bubble order, which the foam keeps spatial for large
// foams (froth/SpatialOrder.h): a block's neighbours are then near it in
// memory.
#pragma once

#include <vector>

#include <Eigen/SparseCore>

#include "froth/Forces.h"
#include "froth/SymmetricBlockMatrix.h"

namespace froth {

// The full symmetric matrix as Eigen CSR (for incomplete Cholesky and for
// inspection; the solver itself works on the blocks).
typedef Eigen::SparseMatrix<Scalar, Eigen::RowMajor, int> SparseMatrix;

class LinearSystem
{
public:
    /// Rebuilds the pattern if the contacts changed (same n and same pairs
    /// keep it), then fills A and b in place.
    void assemble(const Bubbles& b, const Topology& t, const ForceAccumulator& f,
                  const std::vector<Scalar>& mass, Scalar h);
    /// Wall contacts as constraints (Baraff & Witkin's filter): P[i] is the
    /// orthogonal projector on the directions in which bubble i may not move
    /// (its walls' normals; zero: free).  The system becomes
    /// (S A S + m (I - S)) y = S (b - A z), Δv = y + z, S = I - P, z = -P v:
    /// the velocity into the walls stops.  Still SPD.  With a target
    /// (one per bubble), z = P (target - v): the velocity in those directions
    /// becomes the target's (P = I: a bubble whose motion is given).
    void constrain(const Bubbles& b, const std::vector<Mat3>& P, const std::vector<Scalar>& mass,
                   const std::vector<Vec3>* target = nullptr);
    /// Solves A Δv = b, starting from guess (size 3n) when warm.
    SolveReport solve(const Parameters& p, const Vector& guess, Vector& dv) const;

    /// A as a CSR matrix of both halves (made on request).
    const SparseMatrix& matrix() const;
    const Vector& rhs() const { return b_; }
    bool patternRebuilt() const { return rebuilt_; }

private:
    SolveReport solveFiltered(const Parameters& p, const Vector& guess, Vector& dv) const;
    void buildPattern(const Bubbles& b, const Topology& t);
    SymmetricBlockMatrix A_;
    Vector b_;
    std::vector<std::pair<std::int32_t, std::int32_t>> patternContacts_, patternApproaching_;
    std::vector<std::int32_t> edgeBlock_; // off-diagonal block of contact e (in the row of its smaller end)
    bool rebuilt_ = false;
    Vector z_; // the constrained part of Δv (empty: none)
    mutable std::vector<double> minv_; // the block-Jacobi inverse and the PCG vectors, reused
    mutable PcgWorkspace work_;
    mutable SparseMatrix csr_;  // matrix()'s copy
    mutable bool csrValid_ = false;
};

} // namespace froth
