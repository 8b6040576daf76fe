// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
#include "froth/StepLimits.h"

#include <algorithm>
#include <cmath>

namespace froth {

void StepLimits::build(const Bubbles& b, const Topology& t, const BubbleSamples& s, Scalar maxDisplacement,
                       const std::vector<std::uint8_t>& pinned)
{
    const bool anyPinned = pinned.size() == b.size();
    auto given = [&](std::size_t i) { return anyPinned && pinned[i]; };
    pairs_.clear();
    normals_.clear();
    if (!std::isfinite(maxDisplacement)) return;
    auto addPairs = [&](const auto& pairs, bool contact) {
        for (const auto& [i, j] : pairs)
        {
            if (given(std::size_t(i)) && given(std::size_t(j))) continue;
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
        if (!std::isfinite(dist) || !(gn > 0) || given(i)) return;
        normals_.push_back({std::int32_t(i), g / gn, maxDisplacement * r + std::max<Scalar>(0, std::abs(dist) - r)});
    };
    for (std::size_t i = 0; i < b.size(); ++i)
    {
        if (s.hasLiquid && i < s.phi.size()) addNormal(i, s.phi[i], s.gradPhi[i]);
        if (s.hasSolid && i < s.wall.size()) addNormal(i, s.wall[i], s.gradWall[i]);
    }
}

bool StepLimits::breaks(const std::vector<Vec3>& v, const Vector& dv, Scalar w, Scalar h, Scalar target,
                        bool prediction, std::vector<std::uint8_t>* mark, std::size_t* count) const
{
    auto vel = [&](std::int32_t i) -> Vec3 { return v[i] + w * dv.segment<3>(3 * std::size_t(i)); };
    bool broken = false;
    // Without marks, the first broken constraint answers.
    auto broke = [&](std::int32_t i, std::int32_t j) {
        broken = true;
        if (!mark) return true;
        for (const std::int32_t k : {i, j})
            if (k >= 0 && !(*mark)[k]) { (*mark)[k] = 1; ++*count; }
        return false;
    };
    for (const Pair& p : pairs_)
    {
        if (!p.contact && prediction) continue;
        const Vec3 rel = vel(p.i) - vel(p.j);
        const Scalar rn = rel.dot(p.n);
        if (!p.contact)
        {
            if (h * std::max<Scalar>(0, -rn) > target * p.allowance && broke(p.i, p.j)) return true;
            continue;
        }
        // Inside the ellipse of the normal and the tangential allowance.
        const Scalar an = target * p.allowance / h, at = target * p.slip / h;
        if (rn * rn / (an * an) + std::max<Scalar>(0, rel.squaredNorm() - rn * rn) / (at * at) > 1 && broke(p.i, p.j))
            return true;
    }
    if (!prediction)
        for (const Normal& q : normals_)
            if (h * std::abs(vel(q.i).dot(q.n)) > target * q.allowance && broke(q.i, -1)) return true;
    return broken;
}

bool StepLimits::fits(const std::vector<Vec3>& v, const Vector& dv, Scalar w, Scalar h, Scalar target, bool prediction) const
{
    return !breaks(v, dv, w, h, target, prediction, nullptr, nullptr);
}

std::size_t StepLimits::failing(const std::vector<Vec3>& v, const Vector& dv, Scalar w, Scalar h, Scalar target,
                                bool prediction, std::vector<std::uint8_t>& mark) const
{
    std::size_t count = 0;
    breaks(v, dv, w, h, target, prediction, &mark, &count);
    return count;
}

Scalar StepLimits::factor(const std::vector<Vec3>& v, const Vector& dv, Scalar w, Scalar h, Scalar target,
                          std::initializer_list<Scalar> candidates, bool prediction) const
{
    for (Scalar c : candidates)
        if (fits(v, dv, c * w, c * h, target, prediction)) return c;
    return *(candidates.end() - 1);
}

Scalar StepLimits::factorAllowing(const std::vector<Vec3>& v, const Vector& dv, Scalar w, Scalar h, Scalar target,
                                  std::initializer_list<Scalar> candidates, bool prediction, std::size_t maxBubbles) const
{
    std::vector<std::uint8_t> mark;
    for (Scalar c : candidates)
    {
        if (fits(v, dv, c * w, c * h, target, prediction)) return c;
        if (maxBubbles == 0) continue;
        mark.assign(v.size(), 0);
        if (failing(v, dv, c * w, c * h, target, prediction, mark) <= maxBubbles) return c;
    }
    return *(candidates.end() - 1);
}

} // namespace froth
