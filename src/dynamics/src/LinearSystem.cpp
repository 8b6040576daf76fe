#include "froth/LinearSystem.h"

#include <algorithm>
#include <cstdint>

#include <Eigen/IterativeLinearSolvers>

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

namespace {

// Spreads the low 10 bits of v to every third bit.
std::uint32_t spread3(std::uint32_t v)
{
    v &= 0x3ff;
    v = (v | (v << 16)) & 0x030000ff;
    v = (v | (v << 8)) & 0x0300f00f;
    v = (v | (v << 4)) & 0x030c30c3;
    v = (v | (v << 2)) & 0x09249249;
    return v;
}

// Vectors of 3-blocks between bubble order and the Morton numbering.
void toMorton(const std::vector<std::int32_t>& order, const Vector& bubbleOrder, Vector& morton)
{
    morton.resize(bubbleOrder.size());
    for (std::size_t k = 0; k < order.size(); ++k)
        morton.segment<3>(3 * Eigen::Index(k)) = bubbleOrder.segment<3>(3 * Eigen::Index(order[k]));
}

void fromMorton(const std::vector<std::int32_t>& order, const Vector& morton, Vector& bubbleOrder)
{
    bubbleOrder.resize(morton.size());
    for (std::size_t k = 0; k < order.size(); ++k)
        bubbleOrder.segment<3>(3 * Eigen::Index(order[k])) = morton.segment<3>(3 * Eigen::Index(k));
}

} // namespace

void LinearSystem::buildPattern(const Bubbles& b, const Topology& t)
{
    const std::size_t n = b.size();
    // Morton order of the centres (1024 cells per axis of the bounding box).
    // CGAL's spatial_sort was tried: its multiscale order (made for
    // incremental insertion) left the 100K solve 10 % slower (0.81 s
    // against 0.72-0.74 s).
    {
        Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
        for (const Vec3& x : b.x)
        {
            lo = lo.cwiseMin(x);
            hi = hi.cwiseMax(x);
        }
        const Vec3 scale = (1023.0 / (hi - lo).array().max(1e-300)).matrix();
        std::vector<std::pair<std::uint32_t, std::int32_t>> keys(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            const Vec3 q = (b.x[i] - lo).cwiseProduct(scale);
            keys[i] = {spread3(std::uint32_t(q.x())) | spread3(std::uint32_t(q.y())) << 1 |
                           spread3(std::uint32_t(q.z())) << 2,
                       std::int32_t(i)};
        }
        std::sort(keys.begin(), keys.end());
        order_.resize(n);
        rank_.resize(n);
        for (std::size_t k = 0; k < n; ++k)
        {
            order_[k] = keys[k].second;
            rank_[std::size_t(keys[k].second)] = std::int32_t(k);
        }
    }
    // Row k: the diagonal block, then one block per distinct larger end of
    // its contacts, sorted; flat arrays, no per-bubble allocations (the
    // pattern is rebuilt whenever a contact changes).
    const std::size_t m = t.contacts.size();
    std::vector<std::int32_t> start(n + 1, 0);
    for (const auto& [i, j] : t.contacts) ++start[std::size_t(std::min(rank_[i], rank_[j])) + 1];
    for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
    struct Entry { std::int32_t j; std::int32_t e; };
    const std::size_t total = std::size_t(start[n]);
    std::vector<Entry> entries(total);
    std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t e = 0; e < m; ++e)
    {
        const std::int32_t p = rank_[t.contacts[e].first], q = rank_[t.contacts[e].second];
        entries[std::size_t(fill[std::size_t(std::min(p, q))]++)] = {std::max(p, q), std::int32_t(e)};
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
    if (rebuilt_) buildPattern(bub, t);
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
        add(A_.rowStart[std::size_t(rank_[i])], mass[i] * Mat3::Identity() - h * f.dfdv[i] - h2 * f.dfdx[i]);
        b_.segment<3>(3 * i) = h * (f.f[i] + h * (f.dfdx[i] * bub.v[i]));
    }
    for (std::size_t e = 0; e < t.contacts.size(); ++e)
    {
        const auto [i, j] = t.contacts[e];
        // Block (i, j); its transpose is block (j, i).
        const Mat3 O = -h * f.dfdvEdge[e] * Mat3::Identity() - h2 * f.dfdxEdge[e];
        if (rank_[i] < rank_[j]) add(edgeBlock_[e], O);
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
    Vector zm, wm(3 * Eigen::Index(n));
    toMorton(order_, z, zm);
    A_.multiply(zm.data(), wm.data());
    Vector w;
    fromMorton(order_, wm, w);
    w = b_ - w;
    typedef Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> Block;
    for (std::size_t k = 0; k < n; ++k)
        for (std::int32_t s = A_.rowStart[k]; s < A_.rowStart[k + 1]; ++s)
        {
            const std::size_t l = std::size_t(A_.col[std::size_t(s)]);
            const std::size_t i = std::size_t(order_[k]), j = std::size_t(order_[l]);
            Block B(A_.val.data() + 9 * std::size_t(s));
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
    for (std::size_t k = 0; k < n; ++k)
        for (std::int32_t s = A_.rowStart[k]; s < A_.rowStart[k + 1]; ++s)
        {
            const std::size_t l = std::size_t(A_.col[std::size_t(s)]);
            const int i = order_[k], j = order_[l];
            const double* v = A_.val.data() + 9 * std::size_t(s);
            for (int a = 0; a < 3; ++a)
                for (int c = 0; c < 3; ++c)
                {
                    T.emplace_back(3 * i + a, 3 * j + c, v[3 * a + c]);
                    if (j != i) T.emplace_back(3 * j + c, 3 * i + a, v[3 * a + c]);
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
        Vector bm, dvm;
        toMorton(order_, b_, bm);
        if (p.warmStart && guess.size() == b_.size()) toMorton(order_, guess, dvm);
        else dvm = Vector::Zero(b_.size());
        const SolveReport r = conjugateGradient(
            A_, blockJacobiInverse(A_, p.preconditioner == Preconditioner::jacobi), bm, p.pcgTolerance,
            p.pcgMaxIterations, dvm);
        fromMorton(order_, dvm, dv);
        return r;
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
