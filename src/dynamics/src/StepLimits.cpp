// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
#include "froth/StepLimits.h"

#include <algorithm>
#include <cmath>

namespace froth {

void StepLimits::build(const Bubbles& b, const Topology& t, const BubbleSamples& s, Scalar maxDisplacement)
{
    pairs_.clear();
    normals_.clear();
    if (!std::isfinite(maxDisplacement)) return;
    auto addPairs = [&](const auto& pairs, bool contact) {
        for (const auto& [i, j] : pairs)
        {
            const Vec3 d = b.x[i] - b.x[j];
            const Scalar len = d.norm(), gap = len - b.r[i] - b.r[j];
            const Vec3 n = len > 0 ? Vec3(d / len) : Vec3::UnitZ().eval();
            pairs_.push_back({i, j, maxDisplacement * std::min(b.r[i], b.r[j]) + std::max<Scalar>(0, gap),
                              maxDisplacement * Scalar(0.5) * (b.r[i] + b.r[j]), contact, n});
        }
    };
    addPairs(t.contacts, true);
    addPairs(t.weakNeighbours, false);
    // The liquid surface and the walls, at any distance: a step may carry a
    // bubble to the surface band (or a wall) and maxDisplacement radii into
    // it, not across it.  The surface friction looks ahead over the step
    // (ForceInput::lookahead), so the bubble that arrives is already held.
    auto addNormal = [&](std::size_t i, Scalar dist, const Vec3& g) {
        const Scalar r = b.r[i], gn = g.norm();
        if (!std::isfinite(dist) || !(gn > 0)) return;
        normals_.push_back({std::int32_t(i), g / gn, maxDisplacement * r + std::max<Scalar>(0, std::abs(dist) - r)});
    };
    for (std::size_t i = 0; i < b.size(); ++i)
    {
        if (s.hasLiquid && i < s.phi.size()) addNormal(i, s.phi[i], s.gradPhi[i]);
        if (s.hasSolid && i < s.wall.size()) addNormal(i, s.wall[i], s.gradWall[i]);
    }
}

bool StepLimits::fits(const std::vector<Vec3>& v, const Vector& dv, Scalar w, Scalar h, Scalar target, bool prediction) const
{
    auto vel = [&](std::int32_t i) -> Vec3 { return v[i] + w * dv.segment<3>(3 * std::size_t(i)); };
    for (const Pair& p : pairs_)
    {
        if (!p.contact && prediction) continue;
        const Vec3 rel = vel(p.i) - vel(p.j);
        const Scalar rn = rel.dot(p.n);
        if (!p.contact)
        {
            if (h * std::max<Scalar>(0, -rn) > target * p.allowance) return false;
            continue;
        }
        // Inside the ellipse of the normal and the tangential allowance.
        const Scalar an = target * p.allowance / h, at = target * p.slip / h;
        if (rn * rn / (an * an) + std::max<Scalar>(0, rel.squaredNorm() - rn * rn) / (at * at) > 1) return false;
    }
    if (!prediction)
    for (const Normal& q : normals_)
        if (h * std::abs(vel(q.i).dot(q.n)) > target * q.allowance) return false;
    return true;
}

Scalar StepLimits::factor(const std::vector<Vec3>& v, const Vector& dv, Scalar w, Scalar h, Scalar target,
                          std::initializer_list<Scalar> candidates, bool prediction) const
{
    for (Scalar c : candidates)
        if (fits(v, dv, c * w, c * h, target, prediction)) return c;
    return *(candidates.end() - 1);
}

} // namespace froth
