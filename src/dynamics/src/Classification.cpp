// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
#include "froth/Classification.h"

#include <cmath>

namespace froth {

std::vector<Vec3> sphereDirections(int n)
{
    std::vector<Vec3> d(n);
    const Scalar golden = pi * (3 - std::sqrt(5.0));
    for (int k = 0; k < n; ++k)
    {
        const Scalar z = 1 - (2 * k + 1) / Scalar(n), s = std::sqrt(1 - z * z);
        d[k] = Vec3(s * std::cos(golden * k), s * std::sin(golden * k), z);
    }
    return d;
}

bool coveredByNeighbour(const Bubbles& b, const Adjacency& adj, std::size_t i, const Vec3& p)
{
    for (auto k = adj.offset[i]; k < adj.offset[i + 1]; ++k)
    {
        const auto j = adj.index[k];
        if ((p - b.x[j]).squaredNorm() <= b.r[j] * b.r[j]) return true;
    }
    return false;
}

namespace {
// Smooth exposure of a sample: 0 inside a neighbouring ball, 1 beyond
// (1 + eps) r_j of every neighbour, smooth between; > 0 exactly when the
// sample is not covered, so the class follows the sampling rule while the
// surface weight stays continuous.
constexpr Scalar eps = 0.1;
Scalar exposure(const Bubbles& b, const Adjacency& adj, std::size_t i, const Vec3& p)
{
    Scalar e = 1;
    for (auto k = adj.offset[i]; k < adj.offset[i + 1]; ++k)
    {
        const auto j = adj.index[k];
        // Most neighbours are beyond (1 + eps) r_j: no root for them.
        const Scalar d2 = (p - b.x[j]).squaredNorm(), rj = b.r[j];
        if (d2 >= (1 + eps) * (1 + eps) * rj * rj) continue;
        const Scalar d = std::sqrt(d2) / rj;
        if (d <= 1) return 0;
        if (d < 1 + eps)
        {
            const Scalar t = (d - 1) / eps;
            e *= t * t * (3 - 2 * t);
        }
    }
    return e;
}
} // namespace

void classify(const Bubbles& b, const Adjacency& adj, const LiquidField* liquid,
              const std::vector<Vec3>& dirs, BubbleSamples& s,
              std::vector<BubbleClass>& cls, std::vector<std::uint8_t>& exposed,
              bool tangentPlane)
{
    const std::size_t n = b.size(), m = dirs.size();
    cls.assign(n, BubbleClass::air);
    exposed.assign(n, 2); // 2: not sampled
    s.surfaceWeight.assign(n, 0);
    if (!liquid) return;

    std::vector<std::int32_t> cand;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (s.phi[i] < -b.r[i]) cls[i] = BubbleClass::liquid;
        else if (s.phi[i] <= b.r[i]) cand.push_back(i);
    }
    if (cand.empty()) return;

    // One batch of phi queries for all candidate spheres, or the tangent
    // planes (candidates are within r of the surface, where grad phi is set).
    std::vector<Vec3> pts(cand.size() * m);
    std::vector<Scalar> phi(cand.size() * m);
    for (std::size_t c = 0; c < cand.size(); ++c)
        for (std::size_t k = 0; k < m; ++k)
        {
            const std::size_t i = cand[c];
            pts[c * m + k] = b.x[i] + b.r[i] * dirs[k];
            if (tangentPlane) phi[c * m + k] = s.phi[i] + b.r[i] * s.gradPhi[i].dot(dirs[k]);
        }
    if (!tangentPlane)
    {
        std::vector<Hint> hints(cand.size() * m);
        for (std::size_t c = 0; c < cand.size(); ++c)
            for (std::size_t k = 0; k < m; ++k) hints[c * m + k] = b.hint[cand[c]];
        liquid->samplePhi(pts.size(), pts.data(), hints.data(), phi.data());
    }

    for (std::size_t c = 0; c < cand.size(); ++c)
    {
        const std::size_t i = cand[c];
        Scalar wet = 0, wetExposed = 0;
        bool air = false;
        for (std::size_t k = 0; k < m; ++k)
        {
            const Scalar ph = phi[c * m + k];
            const Vec3& p = pts[c * m + k];
            if (ph < 0)
            {
                // Wetness of a sample rises smoothly from the surface.
                const Scalar w = std::min<Scalar>(1, -ph / (eps * b.r[i]));
                wet += w;
                wetExposed += w * exposure(b, adj, i, p);
            }
            else if (!air && !coveredByNeighbour(b, adj, i, p))
                air = true;
        }
        exposed[i] = air;
        if (wetExposed > 0)
        {
            cls[i] = BubbleClass::surface;
            s.surfaceWeight[i] = surfaceWindow(s.phi[i], b.r[i]) * wetExposed / wet;
        }
    }
}

bool exposedToAir(const Bubbles& b, const Adjacency& adj, const BubbleSamples& s,
                  const std::vector<Vec3>& dirs, const std::vector<std::uint8_t>& sampled, std::size_t i)
{
    if (sampled[i] != 2) return sampled[i] != 0;
    if (s.phi[i] < -b.r[i]) return false; // in the liquid
    // All of the sphere is in the air (|grad phi| = 1): any uncovered sample.
    for (const Vec3& d : dirs)
        if (!coveredByNeighbour(b, adj, i, b.x[i] + b.r[i] * d)) return true;
    return false;
}

} // namespace froth
