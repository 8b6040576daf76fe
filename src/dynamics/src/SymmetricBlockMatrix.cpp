// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
#include "froth/SymmetricBlockMatrix.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/LU>

#include "froth/CpuClones.h"

// An AVX2 kernel for the product, chosen at run time (GCC and Clang on x86-64;
// not in a FROTH_PORTABLE build).
#if !defined(FROTH_PORTABLE) && defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define FROTH_AVX2_KERNEL 1
#include <immintrin.h>
#else
#define FROTH_AVX2_KERNEL 0
#endif

namespace froth {

namespace {

typedef Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> ConstBlock;

} // namespace

double SymmetricBlockMatrix::multiplyPortable(const double* x, double* y) const
{
    const std::size_t nb = blockRows();
    for (std::size_t k = 0; k < 3 * nb; ++k) y[k] = 0.0;
    double xy = 0.0;
    for (std::size_t i = 0; i < nb; ++i)
    {
        const double* xi = x + 3 * i;
        const double* D = diag.data() + 6 * i;
        // y_i already holds the transposed blocks of the rows above.
        double y0 = y[3 * i] + D[0] * xi[0] + D[1] * xi[1] + D[2] * xi[2];
        double y1 = y[3 * i + 1] + D[1] * xi[0] + D[3] * xi[1] + D[4] * xi[2];
        double y2 = y[3 * i + 2] + D[2] * xi[0] + D[4] * xi[1] + D[5] * xi[2];
        const float* B = off.data() + 6 * std::size_t(rowStart[i]);
        for (std::int32_t k = rowStart[i]; k < rowStart[i + 1]; ++k, B += 6)
        {
            const double* xj = x + 3 * std::size_t(col[k]);
            double* yj = y + 3 * std::size_t(col[k]);
            y0 += B[0] * xj[0] + B[1] * xj[1] + B[2] * xj[2];
            y1 += B[1] * xj[0] + B[3] * xj[1] + B[4] * xj[2];
            y2 += B[2] * xj[0] + B[4] * xj[1] + B[5] * xj[2];
            yj[0] += B[0] * xi[0] + B[1] * xi[1] + B[2] * xi[2];
            yj[1] += B[1] * xi[0] + B[3] * xi[1] + B[4] * xi[2];
            yj[2] += B[2] * xi[0] + B[4] * xi[1] + B[5] * xi[2];
        }
        y[3 * i] = y0;
        y[3 * i + 1] = y1;
        y[3 * i + 2] = y2;
        // Rows below add only to later rows: y_i is final here.
        xy += xi[0] * y0 + xi[1] * y1 + xi[2] * y2;
    }
    return xy;
}

#if FROTH_AVX2_KERNEL
namespace {

// The product with AVX2 and FMA: a block's three columns as 4-lane vectors
// (lane 3 unused), six FMAs per block instead of 36 scalar operations.  With
// the prefetch below it is faster than multiplyPortable, in cache and out of
// it (doc/speed-vs-error.md).  Selected at run time where the CPU has both.
constexpr std::int32_t kAhead = 64;

__attribute__((target("avx2,fma"))) double multiplyAvx2(const SymmetricBlockMatrix& A, const double* x, double* y)
{
    const std::size_t nb = A.blockRows();
    for (std::size_t k = 0; k < 3 * nb; ++k) y[k] = 0.0;
    double xy = 0.0;
    const std::int32_t* rowStart = A.rowStart.data();
    const std::int32_t* col = A.col.data();
    const std::int32_t m = nb ? rowStart[nb] : 0;
    for (std::size_t i = 0; i < nb; ++i)
    {
        const double* xi = x + 3 * i;
        const double* D = A.diag.data() + 6 * i;
        // y_i already holds the transposed blocks of the rows above.
        const double d0 = y[3 * i] + D[0] * xi[0] + D[1] * xi[1] + D[2] * xi[2];
        const double d1 = y[3 * i + 1] + D[1] * xi[0] + D[3] * xi[1] + D[4] * xi[2];
        const double d2 = y[3 * i + 2] + D[2] * xi[0] + D[4] * xi[1] + D[5] * xi[2];
        __m256d acc = _mm256_set_pd(0.0, d2, d1, d0);
        const __m256d xi0 = _mm256_set1_pd(xi[0]), xi1 = _mm256_set1_pd(xi[1]), xi2 = _mm256_set1_pd(xi[2]);
        const float* B = A.off.data() + 6 * std::size_t(rowStart[i]);
        const std::int32_t end = rowStart[i + 1];
        for (std::int32_t k = rowStart[i]; k < end; ++k, B += 6)
        {
            // (xx, xy, xz, yy) and (yz, zz, 0, 0): exactly the block's 6 floats.
            const __m128 lo = _mm_loadu_ps(B);
            const __m128 hi = _mm_castpd_ps(_mm_load_sd(reinterpret_cast<const double*>(B + 4)));
            const __m128 mid = _mm_shuffle_ps(lo, hi, _MM_SHUFFLE(1, 0, 3, 2)); // (xz, yy, yz, zz)
            const __m256d c0 = _mm256_cvtps_pd(lo);                                        // (xx, xy, xz, .)
            const __m256d c1 = _mm256_cvtps_pd(_mm_shuffle_ps(lo, hi, _MM_SHUFFLE(2, 0, 3, 1))); // (xy, yy, yz, .)
            const __m256d c2 = _mm256_cvtps_pd(_mm_shuffle_ps(mid, hi, _MM_SHUFFLE(2, 1, 2, 0))); // (xz, yz, zz, .)
            const double* xj = x + 3 * std::size_t(col[k]);
            double* yj = y + 3 * std::size_t(col[k]);
            // The columns' bubbles are scattered over arrays larger than L2:
            // fetch those of a later block now (64 blocks ahead; the gain is
            // in doc/speed-vs-error.md).
            const std::size_t ahead = 3 * std::size_t(col[std::min(k + kAhead, m - 1)]);
            _mm_prefetch(reinterpret_cast<const char*>(x + ahead), _MM_HINT_T0);
            _mm_prefetch(reinterpret_cast<const char*>(y + ahead), _MM_HINT_T0);
            __m256d ti = _mm256_mul_pd(c0, _mm256_broadcast_sd(xj));
            ti = _mm256_fmadd_pd(c1, _mm256_broadcast_sd(xj + 1), ti);
            ti = _mm256_fmadd_pd(c2, _mm256_broadcast_sd(xj + 2), ti);
            acc = _mm256_add_pd(acc, ti);
            __m256d tj = _mm256_mul_pd(c0, xi0);
            tj = _mm256_fmadd_pd(c1, xi1, tj);
            tj = _mm256_fmadd_pd(c2, xi2, tj);
            // Three lanes back: the fourth is the next bubble's.
            _mm_storeu_pd(yj, _mm_add_pd(_mm_loadu_pd(yj), _mm256_castpd256_pd128(tj)));
            _mm_store_sd(yj + 2, _mm_add_sd(_mm_load_sd(yj + 2), _mm256_extractf128_pd(tj, 1)));
        }
        alignas(32) double yi[4];
        _mm256_store_pd(yi, acc);
        y[3 * i] = yi[0];
        y[3 * i + 1] = yi[1];
        y[3 * i + 2] = yi[2];
        // Rows below add only to later rows: y_i is final here.
        xy += xi[0] * yi[0] + xi[1] * yi[1] + xi[2] * yi[2];
    }
    return xy;
}

bool cpuHasAvx2Fma()
{
    static const bool has = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    return has;
}

} // namespace
#endif

double SymmetricBlockMatrix::multiply(const double* x, double* y) const
{
#if FROTH_AVX2_KERNEL
    if (cpuHasAvx2Fma()) return multiplyAvx2(*this, x, y);
#endif
    return multiplyPortable(x, y);
}

double SymmetricBlockMatrix::multiplyFiltered(double* x, double* y) const
{
    if (filters.empty()) return multiply(x, y);
    std::vector<Vec3> saved(filters.size());
    for (std::size_t f = 0; f < filters.size(); ++f)
    {
        Eigen::Map<Vec3> xi(x + 3 * std::size_t(filters[f].row));
        saved[f] = xi;
        xi = ConstBlock(filters[f].S) * saved[f];
    }
    double xy = multiply(x, y);
    for (std::size_t f = 0; f < filters.size(); ++f)
    {
        const Filter& F = filters[f];
        const ConstBlock S(F.S);
        const Vec3& t = saved[f];
        Eigen::Map<Vec3> yi(y + 3 * std::size_t(F.row));
        const Vec3 rest = F.m * (t - S * t);
        yi = S * yi + rest;
        // multiply counted (S t) . y_i = t . (S y_i); the mass term is new.
        xy += t.dot(rest);
        Eigen::Map<Vec3>(x + 3 * std::size_t(F.row)) = t;
    }
    return xy;
}

void storeSymmetric(const Mat3& B, double* v)
{
    // The mean of the two halves: symmetric against round-off.
    v[0] = B(0, 0);
    v[1] = 0.5 * (B(0, 1) + B(1, 0));
    v[2] = 0.5 * (B(0, 2) + B(2, 0));
    v[3] = B(1, 1);
    v[4] = 0.5 * (B(1, 2) + B(2, 1));
    v[5] = B(2, 2);
}

std::vector<double> blockJacobiInverse(const SymmetricBlockMatrix& A, bool diagonalOnly)
{
    std::vector<double> inv;
    blockJacobiInverse(A, diagonalOnly, inv);
    return inv;
}

FROTH_CPU_CLONES void blockJacobiInverse(const SymmetricBlockMatrix& A, bool diagonalOnly, std::vector<double>& inv)
{
    const std::size_t nb = A.blockRows();
    inv.resize(6 * nb); // every value is written below
    auto invert = [&](const Mat3& D, double* M) {
        bool ok = false;
        if (!diagonalOnly)
        {
            Mat3 Di;
            D.computeInverseWithCheck(Di, ok);
            ok = ok && Di.allFinite();
            if (ok) storeSymmetric(Di, M);
        }
        if (!ok)
        {
            const double d[3] = {D(0, 0), D(1, 1), D(2, 2)};
            M[0] = d[0] != 0.0 ? 1.0 / d[0] : 1.0;
            M[3] = d[1] != 0.0 ? 1.0 / d[1] : 1.0;
            M[5] = d[2] != 0.0 ? 1.0 / d[2] : 1.0;
            M[1] = M[2] = M[4] = 0.0;
        }
    };
    for (std::size_t i = 0; i < nb; ++i) invert(symmetricBlock(A.diag.data() + 6 * i), inv.data() + 6 * i);
    for (const SymmetricBlockMatrix::Filter& F : A.filters)
    {
        const ConstBlock S(F.S);
        const Mat3 D = S * symmetricBlock(A.diag.data() + 6 * std::size_t(F.row)) * S + F.m * (Mat3::Identity() - S);
        invert(D, inv.data() + 6 * std::size_t(F.row));
    }
}

SolveReport conjugateGradient(const SymmetricBlockMatrix& A, const std::vector<double>& Minv, const Vector& b,
                              Scalar tolerance, int maxIterations, Vector& dv)
{
    PcgWorkspace work;
    return conjugateGradient(A, Minv, b, tolerance, maxIterations, dv, work);
}

FROTH_CPU_CLONES SolveReport conjugateGradient(const SymmetricBlockMatrix& A, const std::vector<double>& Minv, const Vector& b,
                              Scalar tolerance, int maxIterations, Vector& dv, PcgWorkspace& work)
{
    SolveReport rep;
    const std::size_t nb = A.blockRows(), n = 3 * nb;
    if (std::size_t(dv.size()) != n) dv = Vector::Zero(Eigen::Index(n));
    const double rhsNorm2 = b.squaredNorm();
    if (rhsNorm2 == 0.0)
    {
        dv.setZero();
        rep.converged = true;
        return rep;
    }
    const double threshold = std::max(tolerance * tolerance * rhsNorm2, std::numeric_limits<double>::min());
    const Eigen::Index N = Eigen::Index(n);
    Vector &r = work.r, &z = work.z, &p = work.p, &q = work.q;
    r.resize(N);
    z.resize(N);
    p.resize(N);
    q.resize(N);
    A.multiplyFiltered(dv.data(), q.data());
    r = b - q;
    double rr = r.squaredNorm();
    auto precondition = [&](std::size_t i, const double* v, double* o) { // o = M_i^-1 v, returns v . o
        const double* M = Minv.data() + 6 * i;
        o[0] = M[0] * v[0] + M[1] * v[1] + M[2] * v[2];
        o[1] = M[1] * v[0] + M[3] * v[1] + M[4] * v[2];
        o[2] = M[2] * v[0] + M[4] * v[1] + M[5] * v[2];
        return v[0] * o[0] + v[1] * o[1] + v[2] * o[2];
    };
    int it = 0;
    if (rr >= threshold)
    {
        double rz = 0.0;
        for (std::size_t i = 0; i < nb; ++i) rz += precondition(i, r.data() + 3 * i, p.data() + 3 * i);
        while (it < maxIterations)
        {
            const double pq = A.multiplyFiltered(p.data(), q.data());
            const double alpha = rz / pq;
            // One pass: the update, the residual and the preconditioned
            // residual (memory traffic is the cost, not arithmetic).
            rr = 0.0;
            const double rzOld = rz;
            rz = 0.0;
            for (std::size_t i = 0; i < nb; ++i)
            {
                double* ri = r.data() + 3 * i;
                for (std::size_t c = 0; c < 3; ++c)
                {
                    dv[3 * i + c] += alpha * p[3 * i + c];
                    ri[c] -= alpha * q[3 * i + c];
                    rr += ri[c] * ri[c];
                }
                rz += precondition(i, ri, z.data() + 3 * i);
            }
            if (rr < threshold) break;
            const double beta = rz / rzOld;
            for (std::size_t k = 0; k < n; ++k) p[k] = z[k] + beta * p[k];
            ++it;
        }
    }
    rep.iterations = it;
    rep.error = std::sqrt(rr / rhsNorm2);
    rep.converged = rep.error <= tolerance && dv.allFinite();
    return rep;
}

} // namespace froth
