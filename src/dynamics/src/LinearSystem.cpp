#include "froth/LinearSystem.h"

#include <algorithm>
#include <cstdint>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/LU>

namespace froth {

namespace {

template <class CG>
SolveReport runCG(CG& cg, const SparseMatrix& A, const Vector& b, const Parameters& p, const Vector& guess, Vector& dv,
                  bool computed = false)
{
    SolveReport rep;
    cg.setTolerance(p.pcgTolerance);
    cg.setMaxIterations(p.pcgMaxIterations);
    if (!computed) cg.compute(A);
    if (p.warmStart && guess.size() == b.size()) dv = cg.solveWithGuess(b, guess);
    else dv = cg.solve(b);
    rep.iterations = int(cg.iterations());
    rep.error = cg.error();
    rep.converged = cg.info() == Eigen::Success && dv.allFinite();
    return rep;
}

} // namespace

void LinearSystem::buildPattern(std::size_t n, const Topology& t)
{
    // Flat CSR of each column block's entries (the diagonal and one per
    // contact end), sorted by row block: no per-bubble allocations, since the
    // pattern is rebuilt whenever a contact changes.
    struct Entry { std::int32_t j; std::int32_t e; }; // e: contact (first end e, second ~e), diagonal INT32_MAX
    const std::size_t m = t.contacts.size();
    std::vector<int> start(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) start[i + 1] = 1;
    for (const auto& [i, j] : t.contacts) { ++start[i + 1]; ++start[j + 1]; }
    for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
    std::vector<Entry> entries(start[n]);
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) entries[fill[i]++] = {std::int32_t(i), INT32_MAX};
    for (std::size_t e = 0; e < m; ++e)
    {
        const auto [i, j] = t.contacts[e];
        entries[fill[i]++] = {j, std::int32_t(e)};
        entries[fill[j]++] = {i, ~std::int32_t(e)};
    }
    diagSlot_.assign(n, 0);
    edgeSlotIJ_.assign(m, 0);
    edgeSlotJI_.assign(m, 0);
    colStart_.assign(n + 1, 0);
    colDeg_.assign(n, 0);
    std::vector<std::int32_t> rows;
    rows.reserve(start[n]);
    std::vector<int> rowStart(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        Entry* L = entries.data() + start[i];
        Entry* R = entries.data() + start[i + 1];
        std::sort(L, R, [](const Entry& a, const Entry& b) { return a.j < b.j; });
        int slot = -1;
        std::int32_t last = -1;
        for (const Entry* x = L; x != R; ++x)
        {
            if (x->j != last) { ++slot; last = x->j; rows.push_back(x->j); }
            if (x->e == INT32_MAX) diagSlot_[i] = slot;
            else if (x->e >= 0) edgeSlotIJ_[x->e] = slot; // row block j in column block i
            else edgeSlotJI_[~x->e] = slot;               // row block i in column block j
        }
        colDeg_[i] = slot + 1;
        colStart_[i + 1] = colStart_[i] + 9 * colDeg_[i];
        rowStart[i + 1] = int(rows.size());
    }
    const Eigen::Index N = 3 * Eigen::Index(n);
    A_.resize(N, N);
    A_.resizeNonZeros(colStart_[n]);
    int* outer = A_.outerIndexPtr();
    int* inner = A_.innerIndexPtr();
    for (std::size_t i = 0; i < n; ++i)
        for (int a = 0; a < 3; ++a)
        {
            const int c0 = colStart_[i] + a * 3 * colDeg_[i];
            outer[3 * i + a] = c0;
            for (int s = 0; s < colDeg_[i]; ++s)
                for (int bb = 0; bb < 3; ++bb) inner[c0 + 3 * s + bb] = 3 * rows[rowStart[i] + s] + bb;
        }
    outer[N] = colStart_[n];
    patternContacts_ = t.contacts;
}

void LinearSystem::assemble(const Bubbles& bub, const Topology& t, const ForceAccumulator& f,
                            const std::vector<Scalar>& mass, Scalar h)
{
    const std::size_t n = bub.size();
    z_.resize(0);
    rebuilt_ = !(A_.rows() == Eigen::Index(3 * n) && patternContacts_ == t.contacts);
    if (rebuilt_) buildPattern(n, t);
    double* val = A_.valuePtr();
    std::fill(val, val + colStart_[n], 0.0);
    auto put = [&](std::size_t col, int slot, const Mat3& B) {
        // B(b, a) is the entry (3 row + b, 3 col + a).
        for (int a = 0; a < 3; ++a)
        {
            double* c = val + colStart_[col] + a * 3 * colDeg_[col] + 3 * slot;
            for (int bb = 0; bb < 3; ++bb) c[bb] += B(bb, a);
        }
    };
    b_.resize(3 * n);
    const Scalar h2 = h * h;
    for (std::size_t i = 0; i < n; ++i)
    {
        const Mat3 D = mass[i] * Mat3::Identity() - h * f.dfdv[i] - h2 * f.dfdx[i];
        put(i, diagSlot_[i], D);
        b_.segment<3>(3 * i) = h * (f.f[i] + h * (f.dfdx[i] * bub.v[i]));
    }
    for (std::size_t e = 0; e < t.contacts.size(); ++e)
    {
        const auto [i, j] = t.contacts[e];
        const Mat3 O = -h * f.dfdvEdge[e] * Mat3::Identity() - h2 * f.dfdxEdge[e];
        put(j, edgeSlotJI_[e], O);             // row block i, column block j
        put(i, edgeSlotIJ_[e], O.transpose()); // row block j, column block i
        b_.segment<3>(3 * i) += h2 * (f.dfdxEdge[e] * bub.v[j]);
        b_.segment<3>(3 * j) += h2 * (f.dfdxEdge[e].transpose() * bub.v[i]);
    }
}

void LinearSystem::constrain(const Bubbles& b, const std::vector<Mat3>& P, const std::vector<Scalar>& mass)
{
    const std::size_t n = b.size();
    z_.resize(0);
    std::vector<Mat3> S(n, Mat3::Identity());
    bool any = false;
    Vector z = Vector::Zero(3 * n);
    for (std::size_t i = 0; i < n; ++i)
        if (P[i].squaredNorm() > 0)
        {
            S[i] -= P[i];
            z.segment<3>(3 * i) = -(P[i] * b.v[i]);
            any = true;
        }
    if (!any) return;
    const Vector w = b_ - A_ * z;
    double* val = A_.valuePtr();
    const int* inner = A_.innerIndexPtr();
    for (std::size_t i = 0; i < n; ++i)
        for (int s = 0; s < colDeg_[i]; ++s)
        {
            const int j = inner[colStart_[i] + 3 * s] / 3;
            Mat3 B;
            for (int a = 0; a < 3; ++a)
                for (int bb = 0; bb < 3; ++bb) B(bb, a) = val[colStart_[i] + a * 3 * colDeg_[i] + 3 * s + bb];
            B = S[j] * B * S[i];
            if (j == int(i)) B += mass[i] * (Mat3::Identity() - S[i]);
            for (int a = 0; a < 3; ++a)
                for (int bb = 0; bb < 3; ++bb) val[colStart_[i] + a * 3 * colDeg_[i] + 3 * s + bb] = B(bb, a);
        }
    for (std::size_t i = 0; i < n; ++i) b_.segment<3>(3 * i) = S[i] * w.segment<3>(3 * i);
    z_ = z;
}

SolveReport LinearSystem::solve(const Parameters& p, const Vector& guess, Vector& dv) const
{
    SolveReport r = solveFiltered(p, guess, dv);
    if (z_.size() == dv.size()) dv += z_;
    return r;
}

// A_'s blocks (i, j >= i), diagonal first: A_ stores block column i as
// rows 3i..3i+2, slot s at colStart_[i] + a 3 colDeg_[i] + 3 s + b, sorted
// by row block, so the blocks above the diagonal start at diagSlot_[i].
void LinearSystem::fillUpperBlocks() const
{
    const std::size_t n = diagSlot_.size();
    SymmetricBlockMatrix& U = upper_;
    U.rowStart.resize(n + 1);
    U.rowStart[0] = 0;
    for (std::size_t i = 0; i < n; ++i) U.rowStart[i + 1] = U.rowStart[i] + colDeg_[i] - diagSlot_[i];
    U.col.resize(std::size_t(U.rowStart[n]));
    U.val.resize(9 * std::size_t(U.rowStart[n]));
    const double* val = A_.valuePtr();
    const int* inner = A_.innerIndexPtr();
    for (std::size_t i = 0; i < n; ++i)
    {
        std::int32_t k = U.rowStart[i];
        const int deg = colDeg_[i];
        for (int s = diagSlot_[i]; s < deg; ++s, ++k)
        {
            U.col[k] = inner[colStart_[i] + 3 * s] / 3;
            double* B = U.val.data() + 9 * std::size_t(k);
            for (int a = 0; a < 3; ++a)
                for (int bb = 0; bb < 3; ++bb) B[3 * a + bb] = val[colStart_[i] + a * 3 * deg + 3 * s + bb];
        }
    }
}

SolveReport LinearSystem::solveFiltered(const Parameters& p, const Vector& guess, Vector& dv) const
{
    switch (p.preconditioner)
    {
    case Preconditioner::jacobi:
    case Preconditioner::blockJacobi:
    {
        fillUpperBlocks();
        if (p.warmStart && guess.size() == b_.size()) dv = guess;
        else dv = Vector::Zero(b_.size());
        return conjugateGradient(upper_, blockJacobiInverse(upper_, p.preconditioner == Preconditioner::jacobi), b_,
                                 p.pcgTolerance, p.pcgMaxIterations, dv);
    }
    case Preconditioner::incompleteCholesky:
    {
        Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper,
                                 Eigen::IncompleteCholesky<Scalar, Eigen::Lower, Eigen::AMDOrdering<int>>> cg;
        cg.compute(A_);
        if (cg.preconditioner().info() == Eigen::Success)
        {
            SolveReport r = runCG(cg, A_, b_, p, guess, dv, true);
            if (r.converged) return r;
        }
        Parameters q = p;
        q.preconditioner = Preconditioner::blockJacobi;
        SolveReport r = solveFiltered(q, guess, dv);
        r.preconditionerFailed = true;
        return r;
    }
    }
    return SolveReport();
}

} // namespace froth
