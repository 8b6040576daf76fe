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
    // Row i: the diagonal block, then one block per distinct larger end of
    // its contacts, sorted; flat arrays, no per-bubble allocations (the
    // pattern is rebuilt whenever a contact changes).
    const std::size_t m = t.contacts.size();
    std::vector<std::int32_t> start(n + 1, 0);
    for (const auto& [i, j] : t.contacts) ++start[std::size_t(std::min(i, j)) + 1];
    for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
    struct Entry { std::int32_t j; std::int32_t e; };
    std::vector<Entry> entries(std::size_t(start[n]));
    std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t e = 0; e < m; ++e)
    {
        const auto [i, j] = t.contacts[e];
        entries[std::size_t(fill[std::size_t(std::min(i, j))]++)] = {std::max(i, j), std::int32_t(e)};
    }
    A_.rowStart.assign(n + 1, 0);
    A_.col.clear();
    A_.col.reserve(n + m);
    edgeBlock_.assign(m, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        A_.col.push_back(std::int32_t(i));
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
    A_.val.resize(9 * A_.col.size());
    patternContacts_ = t.contacts;
}

void LinearSystem::assemble(const Bubbles& bub, const Topology& t, const ForceAccumulator& f,
                            const std::vector<Scalar>& mass, Scalar h)
{
    const std::size_t n = bub.size();
    z_.resize(0);
    csrValid_ = false;
    rebuilt_ = !(A_.blockRows() == n && patternContacts_ == t.contacts);
    if (rebuilt_) buildPattern(n, t);
    std::fill(A_.val.begin(), A_.val.end(), 0.0);
    auto add = [&](std::int32_t block, const Mat3& B) { // row-major
        double* v = A_.val.data() + 9 * std::size_t(block);
        for (int a = 0; a < 3; ++a)
            for (int c = 0; c < 3; ++c) v[3 * a + c] += B(a, c);
    };
    b_.resize(3 * Eigen::Index(n));
    const Scalar h2 = h * h;
    for (std::size_t i = 0; i < n; ++i)
    {
        add(A_.rowStart[i], mass[i] * Mat3::Identity() - h * f.dfdv[i] - h2 * f.dfdx[i]);
        b_.segment<3>(3 * i) = h * (f.f[i] + h * (f.dfdx[i] * bub.v[i]));
    }
    for (std::size_t e = 0; e < t.contacts.size(); ++e)
    {
        const auto [i, j] = t.contacts[e];
        // Block (i, j); its transpose is block (j, i).
        const Mat3 O = -h * f.dfdvEdge[e] * Mat3::Identity() - h2 * f.dfdxEdge[e];
        if (i < j) add(edgeBlock_[e], O);
        else add(edgeBlock_[e], O.transpose());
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
    Vector z = Vector::Zero(3 * Eigen::Index(n));
    for (std::size_t i = 0; i < n; ++i)
        if (P[i].squaredNorm() > 0)
        {
            S[i] -= P[i];
            z.segment<3>(3 * i) = -(P[i] * b.v[i]);
            any = true;
        }
    if (!any) return;
    csrValid_ = false;
    Vector w(3 * Eigen::Index(n));
    A_.multiply(z.data(), w.data());
    w = b_ - w;
    typedef Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> Block;
    for (std::size_t i = 0; i < n; ++i)
        for (std::int32_t k = A_.rowStart[i]; k < A_.rowStart[i + 1]; ++k)
        {
            const std::size_t j = std::size_t(A_.col[std::size_t(k)]);
            Block B(A_.val.data() + 9 * std::size_t(k));
            const Mat3 C = S[i] * Mat3(B) * S[j];
            B = C;
            if (j == i) B += mass[i] * (Mat3::Identity() - S[i]);
        }
    for (std::size_t i = 0; i < n; ++i) b_.segment<3>(3 * i) = S[i] * w.segment<3>(3 * i);
    z_ = z;
}

const SparseMatrix& LinearSystem::matrix() const
{
    if (csrValid_) return csr_;
    const std::size_t n = A_.blockRows();
    std::vector<Eigen::Triplet<Scalar>> T;
    T.reserve(9 * (2 * A_.col.size()));
    for (std::size_t i = 0; i < n; ++i)
        for (std::int32_t k = A_.rowStart[i]; k < A_.rowStart[i + 1]; ++k)
        {
            const std::size_t j = std::size_t(A_.col[std::size_t(k)]);
            const double* v = A_.val.data() + 9 * std::size_t(k);
            for (int a = 0; a < 3; ++a)
                for (int c = 0; c < 3; ++c)
                {
                    T.emplace_back(int(3 * i) + a, int(3 * j) + c, v[3 * a + c]);
                    if (j != i) T.emplace_back(int(3 * j) + c, int(3 * i) + a, v[3 * a + c]);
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
        return conjugateGradient(A_, blockJacobiInverse(A_, p.preconditioner == Preconditioner::jacobi), b_,
                                 p.pcgTolerance, p.pcgMaxIterations, dv);
    }
    case Preconditioner::incompleteCholesky:
    {
        Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper,
                                 Eigen::IncompleteCholesky<Scalar, Eigen::Lower, Eigen::AMDOrdering<int>>> cg;
        const SparseMatrix& A = matrix();
        cg.compute(A);
        if (cg.preconditioner().info() == Eigen::Success)
        {
            SolveReport r = runCG(cg, A, b_, p, guess, dv, true);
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
