#include "froth/SymmetricBlockMatrix.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/LU>

namespace froth {

namespace {

typedef Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> ConstBlock;

} // namespace

double SymmetricBlockMatrix::multiply(const double* x, double* y) const
{
    const std::size_t nb = blockRows();
    for (std::size_t k = 0; k < 3 * nb; ++k) y[k] = 0.0;
    double xy = 0.0;
    for (std::size_t i = 0; i < nb; ++i)
    {
        const double* xi = x + 3 * i;
        const double* D = diag.data() + 9 * i;
        // y_i already holds the transposed blocks of the rows above.
        double y0 = y[3 * i] + D[0] * xi[0] + D[1] * xi[1] + D[2] * xi[2];
        double y1 = y[3 * i + 1] + D[3] * xi[0] + D[4] * xi[1] + D[5] * xi[2];
        double y2 = y[3 * i + 2] + D[6] * xi[0] + D[7] * xi[1] + D[8] * xi[2];
        const double* B = off.data() + 6 * std::size_t(rowStart[i]);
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

std::vector<double> blockJacobiInverse(const SymmetricBlockMatrix& A, bool diagonalOnly)
{
    const std::size_t nb = A.blockRows();
    std::vector<double> inv(9 * nb, 0.0);
    auto invert = [&](const Mat3& D, double* M) {
        bool ok = false;
        if (!diagonalOnly)
        {
            Mat3 Di;
            D.computeInverseWithCheck(Di, ok);
            ok = ok && Di.allFinite();
            if (ok) Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>{M} = Di;
        }
        if (!ok)
            for (int a = 0; a < 3; ++a)
            {
                for (int c = 0; c < 3; ++c) M[3 * a + c] = 0.0;
                M[4 * a] = D(a, a) != 0.0 ? 1.0 / D(a, a) : 1.0;
            }
    };
    for (std::size_t i = 0; i < nb; ++i) invert(ConstBlock(A.diag.data() + 9 * i), inv.data() + 9 * i);
    for (const SymmetricBlockMatrix::Filter& F : A.filters)
    {
        const ConstBlock S(F.S);
        const Mat3 D = S * ConstBlock(A.diag.data() + 9 * std::size_t(F.row)) * S + F.m * (Mat3::Identity() - S);
        invert(D, inv.data() + 9 * std::size_t(F.row));
    }
    return inv;
}

SolveReport conjugateGradient(const SymmetricBlockMatrix& A, const std::vector<double>& Minv, const Vector& b,
                              Scalar tolerance, int maxIterations, Vector& dv)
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
    Vector r(N), z(N), p(N), q(N);
    A.multiplyFiltered(dv.data(), q.data());
    r = b - q;
    double rr = r.squaredNorm();
    auto precondition = [&](const double* in, double* out) { // out = M^-1 in, returns in . out
        double s = 0.0;
        for (std::size_t i = 0; i < nb; ++i)
        {
            const double* M = Minv.data() + 9 * i;
            const double* v = in + 3 * i;
            double* o = out + 3 * i;
            o[0] = M[0] * v[0] + M[1] * v[1] + M[2] * v[2];
            o[1] = M[3] * v[0] + M[4] * v[1] + M[5] * v[2];
            o[2] = M[6] * v[0] + M[7] * v[1] + M[8] * v[2];
            s += v[0] * o[0] + v[1] * o[1] + v[2] * o[2];
        }
        return s;
    };
    int it = 0;
    if (rr >= threshold)
    {
        double rz = precondition(r.data(), p.data());
        while (it < maxIterations)
        {
            const double pq = A.multiplyFiltered(p.data(), q.data());
            const double alpha = rz / pq;
            rr = 0.0;
            for (std::size_t k = 0; k < n; ++k)
            {
                dv[k] += alpha * p[k];
                r[k] -= alpha * q[k];
                rr += r[k] * r[k];
            }
            if (rr < threshold) break;
            const double rzOld = rz;
            rz = precondition(r.data(), z.data());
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
