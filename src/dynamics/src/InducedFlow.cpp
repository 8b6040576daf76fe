// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
#include "froth/InducedFlow.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <cmath>

#include "froth/BallGeometry.h" // pi

namespace froth {

namespace {
// 1 up to reachStart radii, 0 from reachEnd, C1 in between.
Scalar fade(Scalar s)
{
    if (s <= inducedFlowReachStart) return 1;
    if (s >= inducedFlowReachEnd) return 0;
    const Scalar t = (s - inducedFlowReachStart) / (inducedFlowReachEnd - inducedFlowReachStart);
    return 1 - t * t * (3 - 2 * t);
}
} // namespace

void inducedFlow(const Bubbles& b, const std::vector<Scalar>& phi, const std::vector<Vec3>& u, Scalar strength,
                 std::vector<Vec3>& flow)
{
    const std::size_t n = b.size();
    flow.assign(n, Vec3::Zero());
    if (!(strength > 0) || n < 2) return;
    // Each source's radius and dipole moment (strength, depth and relative
    // velocity together).
    std::vector<Scalar> R(n);
    std::vector<Vec3> m(n);
    Scalar sumR = 0;
    std::size_t counted = 0;
    for (std::size_t j = 0; j < n; ++j)
    {
        R[j] = std::cbrt(3 * b.V0[j] / (4 * pi));
        const Scalar s = phi.empty() ? 1 : std::clamp((-phi[j] - b.r[j]) / b.r[j], Scalar(0), Scalar(1));
        m[j] = strength * s * (b.v[j] - (u.empty() ? Vec3::Zero().eval() : u[j]));
        if (!b.x[j].allFinite() || !std::isfinite(R[j]) || !m[j].allFinite()) { m[j].setZero(); continue; }
        sumR += R[j];
        ++counted;
    }
    if (counted < 2 || !(sumR > 0)) return;
    // The targets sorted into a dense grid of cells about an average
    // source's reach across (coarser where the foam is spread far), so that
    // each row of cells a source reaches is one contiguous range of them.
    Vec3 lo = Vec3::Constant(std::numeric_limits<Scalar>::infinity()), hi = -lo;
    for (std::size_t i = 0; i < n; ++i)
        if (b.x[i].allFinite()) { lo = lo.cwiseMin(b.x[i]); hi = hi.cwiseMax(b.x[i]); }
    Scalar cell = inducedFlowReachEnd * sumR / Scalar(counted);
    std::array<long, 3> dims{};
    auto size = [&] {
        for (int a = 0; a < 3; ++a) dims[a] = long(std::floor((hi[a] - lo[a]) / cell)) + 1;
        return double(dims[0]) * double(dims[1]) * double(dims[2]);
    };
    while (size() > 8.0 * double(n) + 64) cell *= 2;
    auto index = [&](Scalar c, int a) { return std::clamp(long(std::floor((c - lo[a]) / cell)), 0L, dims[a] - 1); };
    const std::size_t cells = std::size_t(dims[0] * dims[1] * dims[2]);
    std::vector<std::uint32_t> start(cells + 1, 0), cellOf(n);
    std::vector<std::int32_t> order;
    order.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!b.x[i].allFinite()) { cellOf[i] = std::uint32_t(cells); continue; }
        cellOf[i] = std::uint32_t(index(b.x[i].x(), 0) + dims[0] * (index(b.x[i].y(), 1) + dims[1] * index(b.x[i].z(), 2)));
        ++start[cellOf[i] + 1];
    }
    for (std::size_t k = 0; k < cells; ++k) start[k + 1] += start[k];
    order.resize(start[cells]);
    {
        std::vector<std::uint32_t> at(start.begin(), start.end() - 1);
        for (std::size_t i = 0; i < n; ++i)
            if (cellOf[i] < cells) order[at[cellOf[i]]++] = std::int32_t(i);
    }
    std::vector<Vec3> x(order.size()), sum(order.size(), Vec3::Zero());
    std::vector<Scalar> weight(order.size(), 0);
    for (std::size_t k = 0; k < order.size(); ++k) x[k] = b.x[order[k]];
    for (std::size_t j = 0; j < n; ++j)
    {
        if (m[j].isZero(0)) continue;
        const Scalar reach = inducedFlowReachEnd * R[j], reach2 = reach * reach, Rj = R[j];
        const Vec3& xj = b.x[j];
        const Vec3& mj = m[j];
        const long i0 = index(xj.x() - reach, 0), i1 = index(xj.x() + reach, 0);
        const long j0 = index(xj.y() - reach, 1), j1 = index(xj.y() + reach, 1);
        const long k0 = index(xj.z() - reach, 2), k1 = index(xj.z() + reach, 2);
        for (long kz = k0; kz <= k1; ++kz)
            for (long ky = j0; ky <= j1; ++ky)
            {
                const std::size_t row = std::size_t(dims[0] * (ky + dims[1] * kz));
                for (std::uint32_t q = start[row + i0]; q < start[row + i1 + 1]; ++q)
                {
                    const Vec3 d = x[q] - xj;
                    const Scalar dist2 = d.squaredNorm();
                    if (!(dist2 < reach2) || !(dist2 > 0) || std::size_t(order[q]) == j) continue;
                    const Scalar dist = std::sqrt(dist2), a = Rj / std::max(dist, Rj), c = a * a * a * fade(dist / Rj);
                    const Vec3 e = d / dist;
                    sum[q] += (Scalar(0.5) * c) * (3 * mj.dot(e) * e - mj);
                    weight[q] += c;
                }
            }
    }
    // Superposed, the dipoles of a crowd would add up to a flow faster than
    // any of its bubbles: where their weights (R/d)^3 sum past one, their
    // mean, so that no bubble's flow is faster than its fastest source's w
    // (a drag towards it gives no bubble a speed the others do not have).
    for (std::size_t k = 0; k < order.size(); ++k) flow[order[k]] = sum[k] / std::max<Scalar>(1, weight[k]);
}

} // namespace froth
