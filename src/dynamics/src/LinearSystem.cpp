// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
#include "froth/LinearSystem.h"

#include <algorithm>
#include <cstdint>

#include <Eigen/IterativeLinearSolvers>

#include "froth/CpuClones.h"

namespace froth {

namespace {

// Eigen's CG, its preconditioner already computed on the matrix.
template <class CG>
SolveReport runCG(CG& cg, const Vector& b, const Parameters& p, const Vector& guess, Vector& dv)
{
    SolveReport rep;
    cg.setTolerance(p.pcgTolerance);
    cg.setMaxIterations(p.pcgMaxIterations);
    if (p.warmStart && guess.size() == b.size()) dv = cg.solveWithGuess(b, guess);
    else dv = cg.solve(b);
    rep.iterations = int(cg.iterations());
    rep.error = cg.error();
    rep.converged = cg.info() == Eigen::Success && dv.allFinite();
    return rep;
}

} // namespace

void LinearSystem::buildPattern(const Bubbles& b, const Topology& t)
{
    const std::size_t n = b.size();
    // Row i: one block per distinct larger end of its contacts, sorted; flat
    // arrays, no per-bubble allocations (the pattern is rebuilt whenever a
    // contact changes).  Rows are in bubble order: the foam keeps large foams
    // in a spatial order (froth/SpatialOrder.h), so a block's columns are
    // near it in memory.
    // The approaching pairs follow the contacts: pair e >= contacts.size()
    // is approaching[e - contacts.size()].
    const std::size_t mc = t.contacts.size(), m = mc + t.approaching.size();
    auto pair = [&](std::size_t e) { return e < mc ? t.contacts[e] : t.approaching[e - mc]; };
    std::vector<std::int32_t> start(n + 1, 0);
    for (std::size_t e = 0; e < m; ++e) ++start[std::size_t(std::min(pair(e).first, pair(e).second)) + 1];
    for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
    struct Entry { std::int32_t j; std::int32_t e; };
    const std::size_t total = std::size_t(start[n]);
    std::vector<Entry> entries(total);
    std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t e = 0; e < m; ++e)
    {
        const std::int32_t p = pair(e).first, q = pair(e).second;
        entries[std::size_t(fill[std::size_t(std::min(p, q))]++)] = {std::max(p, q), std::int32_t(e)};
    }
    A_.rowStart.assign(n + 1, 0);
    A_.col.clear();
    A_.col.reserve(m);
    edgeBlock_.assign(m, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        Entry* L = entries.data() + start[i];
        Entry* R = entries.data() + start[i + 1];
        std::sort(L, R, [](const Entry& x, const Entry& y) { return x.j < y.j; });
        for (const Entry* x = L; x != R; ++x)
        {
            if (x == L || x->j != (x - 1)->j) A_.col.push_back(x->j); // a repeated pair shares its block
            edgeBlock_[std::size_t(x->e)] = std::int32_t(A_.col.size()) - 1;
        }
        A_.rowStart[i + 1] = std::int32_t(A_.col.size());
    }
    A_.diag.resize(6 * n);
    A_.off.resize(6 * A_.col.size());
    patternContacts_ = t.contacts;
    patternApproaching_ = t.approaching;
}

FROTH_CPU_CLONES void LinearSystem::assemble(const Bubbles& bub, const Topology& t, const ForceAccumulator& f,
                            const std::vector<Scalar>& mass, Scalar h)
{
    const std::size_t n = bub.size();
    z_.resize(0);
    A_.filters.clear();
    csrValid_ = false;
    rebuilt_ = !(A_.blockRows() == n && patternContacts_ == t.contacts && patternApproaching_ == t.approaching);
    if (rebuilt_) buildPattern(bub, t);
    std::fill(A_.off.begin(), A_.off.end(), 0.0f);
    b_.resize(3 * Eigen::Index(n));
    const Scalar h2 = h * h;
    for (std::size_t i = 0; i < n; ++i)
    {
        storeSymmetric(mass[i] * Mat3::Identity() - h * f.dfdv[i] - h2 * f.dfdx[i], A_.diag.data() + 6 * i);
        b_.segment<3>(3 * i) = h * (f.f[i] + h * (f.dfdx[i] * bub.v[i]));
    }
    for (std::size_t e = 0; e < t.contacts.size(); ++e)
    {
        const auto [i, j] = t.contacts[e];
        // Block (i, j) = block (j, i): symmetric (central pair forces; the
        // mean of the two halves keeps it so against round-off).
        const Mat3& K = f.dfdxEdge[e];
        const double c = -h * f.dfdvEdge[e];
        float* v = A_.off.data() + 6 * std::size_t(edgeBlock_[e]);
        v[0] += float(c - h2 * K(0, 0));
        v[1] -= float(0.5 * h2 * (K(0, 1) + K(1, 0)));
        v[2] -= float(0.5 * h2 * (K(0, 2) + K(2, 0)));
        v[3] += float(c - h2 * K(1, 1));
        v[4] -= float(0.5 * h2 * (K(1, 2) + K(2, 1)));
        v[5] += float(c - h2 * K(2, 2));
        if (e < f.dfdvEdgeNormal.size() && f.dfdvEdgeNormal[e] != 0)
        {
            // The film friction's normal part, a n nᵀ.
            const Vec3 d = bub.x[i] - bub.x[j];
            const Scalar len = d.norm();
            const Vec3 n = len > 0 ? Vec3(d / len) : Vec3::UnitZ().eval();
            const double a = -h * f.dfdvEdgeNormal[e];
            v[0] += float(a * n[0] * n[0]); v[1] += float(a * n[0] * n[1]); v[2] += float(a * n[0] * n[2]);
            v[3] += float(a * n[1] * n[1]); v[4] += float(a * n[1] * n[2]); v[5] += float(a * n[2] * n[2]);
        }
        b_.segment<3>(3 * i) += h2 * (K * bub.v[j]);
        b_.segment<3>(3 * j) += h2 * (K.transpose() * bub.v[i]);
    }
    const std::size_t mc = t.contacts.size();
    for (std::size_t e = 0; e < t.approaching.size(); ++e)
    {
        const auto [i, j] = t.approaching[e];
        const Vec3 d = bub.x[i] - bub.x[j];
        const Scalar len = d.norm();
        const Vec3 n = len > 0 ? Vec3(d / len) : Vec3::UnitZ().eval();
        const double a = -h * f.dfdvApproach[e];
        float* v = A_.off.data() + 6 * std::size_t(edgeBlock_[mc + e]);
        v[0] += float(a * n[0] * n[0]); v[1] += float(a * n[0] * n[1]); v[2] += float(a * n[0] * n[2]);
        v[3] += float(a * n[1] * n[1]); v[4] += float(a * n[1] * n[2]); v[5] += float(a * n[2] * n[2]);
    }
}

void LinearSystem::constrain(const Bubbles& b, const std::vector<Mat3>& P, const std::vector<Scalar>& mass,
                             const std::vector<Vec3>* target)
{
    const std::size_t n = b.size();
    z_.resize(0);
    A_.filters.clear();
    Vector z = Vector::Zero(3 * Eigen::Index(n));
    for (std::size_t i = 0; i < n; ++i)
        if (P[i].squaredNorm() > 0)
        {
            SymmetricBlockMatrix::Filter F;
            F.row = std::int32_t(i);
            Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>{F.S} = Mat3::Identity() - P[i];
            F.m = mass[i];
            A_.filters.push_back(F);
            z.segment<3>(3 * i) = target ? Vec3(P[i] * ((*target)[i] - b.v[i])) : Vec3(-(P[i] * b.v[i]));
        }
    if (A_.filters.empty()) return;
    csrValid_ = false;
    // Right-hand side S (b - A z), with the stored (unfiltered) A.
    Vector w(3 * Eigen::Index(n));
    A_.multiply(z.data(), w.data());
    w = b_ - w;
    b_ = w;
    for (const auto& F : A_.filters)
        b_.segment<3>(3 * Eigen::Index(F.row)) = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(F.S) *
                                                 w.segment<3>(3 * Eigen::Index(F.row));
    z_ = z;
}

const SparseMatrix& LinearSystem::matrix() const
{
    if (csrValid_) return csr_;
    typedef Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> ConstBlock;
    const std::size_t n = A_.blockRows();
    // The operator: S_i B S_j on every block, m (I - S) on filtered diagonals.
    std::vector<Mat3> S(n, Mat3::Identity());
    std::vector<Scalar> filterMass(n, -1); // the filtered rows' masses
    for (const auto& F : A_.filters)
    {
        S[std::size_t(F.row)] = ConstBlock(F.S);
        filterMass[std::size_t(F.row)] = F.m;
    }
    std::vector<Eigen::Triplet<Scalar>> T;
    T.reserve(9 * (n + 2 * A_.col.size()));
    auto put = [&](std::size_t i, std::size_t j, const Mat3& B) {
        for (int a = 0; a < 3; ++a)
            for (int c = 0; c < 3; ++c)
            {
                T.emplace_back(int(3 * i) + a, int(3 * j) + c, B(a, c));
                if (j != i) T.emplace_back(int(3 * j) + c, int(3 * i) + a, B(a, c));
            }
    };
    for (std::size_t i = 0; i < n; ++i)
    {
        Mat3 D = symmetricBlock(A_.diag.data() + 6 * i);
        if (filterMass[i] >= 0) D = S[i] * D * S[i] + filterMass[i] * (Mat3::Identity() - S[i]);
        put(i, i, D);
        for (std::int32_t k = A_.rowStart[i]; k < A_.rowStart[i + 1]; ++k)
        {
            const std::size_t j = std::size_t(A_.col[std::size_t(k)]);
            put(i, j, S[i] * symmetricBlock(A_.off.data() + 6 * std::size_t(k)) * S[j]);
        }
    }
    csr_.resize(3 * Eigen::Index(n), 3 * Eigen::Index(n));
    csr_.setFromTriplets(T.begin(), T.end());
    csrValid_ = true;
    return csr_;
}

SolveReport LinearSystem::solve(const Parameters& p, const Vector& guess, Vector& dv) const
{
    SolveReport r = solveFiltered(p, guess, dv);
    if (z_.size() == dv.size()) dv += z_;
    return r;
}

SolveReport LinearSystem::solveFiltered(const Parameters& p, const Vector& guess, Vector& dv) const
{
    switch (p.preconditioner)
    {
    case Preconditioner::jacobi:
    case Preconditioner::blockJacobi:
    {
        if (p.warmStart && guess.size() == b_.size()) dv = guess;
        else dv = Vector::Zero(b_.size());
        blockJacobiInverse(A_, p.preconditioner == Preconditioner::jacobi, minv_);
        return conjugateGradient(A_, minv_, b_, p.pcgTolerance, p.pcgMaxIterations, dv, work_);
    }
    case Preconditioner::incompleteCholesky:
    {
        Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper,
                                 Eigen::IncompleteCholesky<Scalar, Eigen::Lower, Eigen::AMDOrdering<int>>> cg;
        const SparseMatrix& A = matrix();
        cg.compute(A);
        if (cg.preconditioner().info() == Eigen::Success)
        {
            SolveReport r = runCG(cg, b_, p, guess, dv);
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
