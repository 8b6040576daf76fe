// froth dynamics — the Baraff–Witkin system of method.md §5,
//     (M - h ∂f/∂v - h^2 ∂f/∂x) Δv = h (f_0 + h (∂f/∂x) v_0),
// on a block sparsity pattern (3×3 blocks on the diagonal and on the
// contacts) that is built from the contact list and filled in place, and its
// PCG solve with a choice of preconditioner and a warm start: Jacobi and
// block-Jacobi on the upper 3×3 blocks (SymmetricBlockMatrix.h, 2.4x less
// memory traffic than Eigen's CSR), incomplete Cholesky through Eigen.
#pragma once

#include <vector>

#include <Eigen/SparseCore>

#include "froth/Forces.h"
#include "froth/SymmetricBlockMatrix.h"

namespace froth {

// Row-major: a faster product in CG.  The pattern is filled by column
// blocks; the matrix is symmetric, so the same arrays read as rows.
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
    /// the velocity into the walls stops.  Still SPD.
    void constrain(const Bubbles& b, const std::vector<Mat3>& P, const std::vector<Scalar>& mass);
    /// Solves A Δv = b, starting from guess (size 3n) when warm.
    SolveReport solve(const Parameters& p, const Vector& guess, Vector& dv) const;

    const SparseMatrix& matrix() const { return A_; }
    const Vector& rhs() const { return b_; }
    bool patternRebuilt() const { return rebuilt_; }

private:
    SolveReport solveFiltered(const Parameters& p, const Vector& guess, Vector& dv) const;
    void buildPattern(std::size_t n, const Topology& t);
    void fillUpperBlocks() const;
    SparseMatrix A_;
    Vector b_;
    std::vector<std::pair<std::int32_t, std::int32_t>> patternContacts_;
    std::vector<int> diagSlot_;                 // slot of block (i,i) in column block i
    std::vector<int> edgeSlotIJ_, edgeSlotJI_;  // slot of row block j in column block i, and i in j
    std::vector<int> colStart_, colDeg_;        // first value of column 3i, blocks per column
    bool rebuilt_ = false;
    Vector z_; // the constrained part of Δv (empty: none)
    mutable SymmetricBlockMatrix upper_; // A_'s upper blocks for the PCG (kept: no allocation per solve)
};

} // namespace froth
