// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
#include "froth/LoneBubbles.h"

#include <algorithm>
#include <cmath>
#include <array>
#include <cstdint>
#include <vector>

#include "froth/Forces.h"
#include "CellLists.h"
#include "Segments.h"

namespace froth {

std::vector<std::uint8_t> findLoneBubbles(const Bubbles& b, const Parameters& p, const std::vector<Scalar>& phi,
                                          const std::vector<Scalar>& wall, const std::vector<Vec3>& u, Scalar dt)
{
    const std::vector<std::int32_t> group = findApartGroups(b, p, phi, wall, u, dt, 1);
    std::vector<std::uint8_t> lone(group.size());
    for (std::size_t i = 0; i < group.size(); ++i) lone[i] = group[i] >= 0;
    return lone;
}

std::vector<std::int32_t> findApartGroups(const Bubbles& b, const Parameters& p, const std::vector<Scalar>& phi,
                                          const std::vector<Scalar>& wall, const std::vector<Vec3>& u, Scalar dt,
                                          std::size_t maxGroup)
{
    const std::size_t n = b.size();
    std::vector<std::int32_t> group(n, -1);
    std::vector<std::uint8_t> lone(n, 0);
    if (n == 0) return group;
    const Scalar gn = p.g.norm();
    const Vec3 up = gn > 0 ? Vec3(-p.g / gn) : Vec3::UnitZ().eval();
    // Each bubble's motion over dt: from its velocity towards its steady one
    // (terminal rise plus the liquid's velocity for a bubble that stays in
    // the liquid; the liquid's velocity for the others), so its mean
    // velocity lies within d of e = (v + steady) / 2 (the relaxation to the
    // steady velocity is monotone), with margins of 2 % of the rise and 10 %
    // of the liquid's speed (the flow along the path is not the flow at the
    // centre).
    std::vector<Vec3> e(n);
    std::vector<Scalar> R(n);
    std::vector<std::uint8_t> candidate(n, 0);
    Scalar rmax = 0;
    for (std::size_t i = 0; i < n; ++i) rmax = std::max(rmax, b.r[i]);
    Vec3 frame = Vec3::Zero();
    std::size_t deepCount = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const Scalar req = std::cbrt(3 * b.V0[i] / (4 * pi)), vt = terminalVelocity(p, req);
        const Vec3 ui = u.empty() ? Vec3::Zero().eval() : u[i];
        const bool deep = !phi.empty() && phi[i] < -b.r[i] - 3 * vt * dt;
        const Vec3 steady = (deep && std::isfinite(vt) ? Vec3(vt * up) : Vec3::Zero().eval()) + ui;
        e[i] = 0.5 * (b.v[i] + steady);
        const Scalar d = 0.5 * (steady - b.v[i]).norm() + 0.02 * (std::isfinite(vt) ? vt : 0) + 0.1 * ui.norm();
        R[i] = b.r[i] + 2 * d * dt;
        if (!std::isfinite(R[i]) || !e[i].allFinite()) { R[i] = b.r[i]; e[i].setZero(); continue; }
        // A bubble whose motion is that uncertain, or that could meet a wall,
        // is not lone; nor one at the surface when floating bubbles attract
        // (the weak interaction reaches beyond touch).
        const bool attracts = p.weakAttraction > 0 && !deep;
        candidate[i] = !attracts && R[i] - b.r[i] <= rmax && (wall.empty() || wall[i] > R[i] + e[i].norm() * dt);
        if (deep) { frame += e[i]; ++deepCount; }
    }
    if (std::none_of(candidate.begin(), candidate.end(), [](std::uint8_t c) { return c; })) return group;
    // Capsules in the frame of the deep bubbles' mean motion (mostly short:
    // a swarm rises together): bubble i sweeps the segment x_i ..
    // x_i + (e_i - frame) dt, thickened by R_i; two bubbles can meet only if
    // their capsules do.
    if (deepCount) frame /= Scalar(deepCount);
    // Cells about twice a typical capsule across (no larger than the 2 rMax
    // of a foam of equal bubbles): with radii spanning a factor of 20, cells
    // of 2 rMax held tens of small capsules each, and the pairs among them
    // were most of the search.
    std::vector<Vec3> end(n), lo(n), hi(n);
    std::vector<Scalar> extent;
    extent.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        end[i] = b.x[i] + (e[i] - frame) * dt;
        lo[i] = b.x[i].cwiseMin(end[i]) - Vec3::Constant(R[i]);
        hi[i] = b.x[i].cwiseMax(end[i]) + Vec3::Constant(R[i]);
        if (lo[i].allFinite() && hi[i].allFinite()) extent.push_back((hi[i] - lo[i]).maxCoeff());
    }
    if (extent.empty()) return group;
    std::nth_element(extent.begin(), extent.begin() + extent.size() / 2, extent.end());
    const Scalar coarse = 2 * rmax, cell = std::min(coarse, 2 * extent[extent.size() / 2]);
    auto idx = [&](Scalar c) { return long(std::floor(c / cell)); };
    // Each capsule's cells (a box of them).  One that sweeps far (a box of
    // more than 16^3 cells of 2 rMax) is not lone, nor is any bubble whose
    // capsule it meets: it stays out of the grid and is tested against all.
    std::vector<std::array<long, 6>> box(n);
    std::vector<std::uint8_t> placed(n, 0);
    std::vector<std::int32_t> far;
    std::size_t entries[2] = {0, 0}; // the others', the candidates'
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!lo[i].allFinite() || !hi[i].allFinite()) continue;
        const Vec3 span = ((hi[i] - lo[i]) / coarse).array().floor() + 2;
        if (span.prod() > 4096) { candidate[i] = 0; far.push_back(std::int32_t(i)); continue; }
        box[i] = {idx(lo[i].x()), idx(hi[i].x()), idx(lo[i].y()), idx(hi[i].y()), idx(lo[i].z()), idx(hi[i].z())};
        placed[i] = std::uint8_t(1 + candidate[i]); // the grid it goes to, as counted
        entries[candidate[i]] += std::size_t((box[i][1] - box[i][0] + 1) * (box[i][3] - box[i][2] + 1) * (box[i][5] - box[i][4] + 1));
    }
    for (const auto f : far)
        for (std::size_t i = 0; i < n; ++i)
        {
            if (!candidate[i] || !placed[i]) continue;
            const Scalar reach = R[i] + R[f];
            if (segmentDistance2(b.x[i], end[i], b.x[f], end[f]) < reach * reach) candidate[i] = 0;
        }
    // The candidates in one grid, the others in another: pairs of two others
    // (both in the foam proper anyway) are never visited, so the work is
    // linear, not quadratic, in the fat capsules of bubbles whose motion is
    // uncertain (a swarm released at rest).
    CellLists candidates(entries[1]), others(entries[0]);
    for (std::size_t i = 0; i < n; ++i)
        if (placed[i])
            for (long a = box[i][0]; a <= box[i][1]; ++a)
                for (long c = box[i][2]; c <= box[i][3]; ++c)
                    for (long k = box[i][4]; k <= box[i][5]; ++k)
                        (placed[i] == 2 ? candidates : others).add(CellLists::key(a, c, k), std::int32_t(i));
    candidates.finish();
    others.finish();
    if (maxGroup <= 1)
    {
        for (std::size_t i = 0; i < n; ++i) lone[i] = candidate[i];
        candidates.forEachPairWith(others, [&](std::int32_t i, std::int32_t j) {
            if (!lone[i] && !lone[j]) return;
            const Scalar reach = R[i] + R[j];
            if (segmentDistance2(b.x[i], end[i], b.x[j], end[j]) < reach * reach) lone[i] = lone[j] = 0;
        });
        for (std::size_t i = 0; i < n; ++i)
            if (lone[i]) group[i] = std::int32_t(i);
        return group;
    }
    // Groups: the connected components of the capsules that meet (a pair
    // with a candidate in it).  A candidate that meets another bubble is in
    // the foam proper's group: it is no candidate from then on.
    std::vector<std::int32_t> parent(n);
    for (std::size_t i = 0; i < n; ++i) parent[i] = std::int32_t(i);
    auto root = [&](std::int32_t i) {
        while (parent[i] != i) i = parent[i] = parent[parent[i]];
        return i;
    };
    candidates.forEachPairWith(others, [&](std::int32_t i, std::int32_t j) {
        if (!candidate[i] && !candidate[j]) return;
        const auto a = root(i), c = root(j);
        if (a == c) return;
        const Scalar reach = R[i] + R[j];
        if (segmentDistance2(b.x[i], end[i], b.x[j], end[j]) >= reach * reach) return;
        if (!candidate[i] || !candidate[j]) candidate[i] = candidate[j] = 0;
        else parent[std::max(a, c)] = std::min(a, c);
    });
    // Apart: every member a candidate, and not too many of them.
    std::vector<std::int32_t> size(n, 0);
    std::vector<std::uint8_t> all(n, 1);
    for (std::size_t i = 0; i < n; ++i)
    {
        const auto a = root(std::int32_t(i));
        ++size[a];
        all[a] &= candidate[i];
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        const auto a = root(std::int32_t(i));
        if (all[a] && std::size_t(size[a]) <= maxGroup) group[i] = a;
    }
    return group;
}

LoneReport advanceLoneBubbles(Bubbles& lone, const Parameters& p, const LiquidField* liquid, const SolidField* solid,
                              Scalar dt, const std::vector<Vec3>* flow)
{
    LoneReport rep;
    const std::size_t n = lone.size();
    rep.bubbles = n;
    if (n == 0) return rep;
    std::vector<Scalar> left(n, dt), hNext(n, std::min(dt, p.maxStep));
    std::vector<std::int32_t> active(n);
    for (std::size_t i = 0; i < n; ++i) active[i] = std::int32_t(i);
    const Topology none;
    const bool velocity = liquid && p.dragCoefficient > 0;
    const bool solids = solid && (p.solidAttraction > 0 || p.solidAdhesion > 0);
    Bubbles a;
    BubbleSamples s;
    ForceAccumulator f;
    while (!active.empty())
    {
        ++rep.rounds;
        // The active bubbles as a foam of their own, with no neighbours.
        const std::size_t m = active.size();
        a.clear();
        a.reserve(m);
        for (auto i : active)
        {
            a.push(lone.id[i], lone.x[i], lone.v[i], lone.r[i], lone.V0[i], lone.hint[i]);
            a.age.back() = lone.age[i];
            a.touchedSolid.back() = lone.touchedSolid[i];
        }
        s.hasLiquid = liquid != nullptr;
        s.hasVelocity = velocity;
        s.hasSolid = solids;
        s.phi.assign(m, std::numeric_limits<Scalar>::infinity());
        s.gradPhi.assign(m, Vec3::Zero());
        s.u.assign(velocity ? m : 0, Vec3::Zero());
        if (liquid) liquid->sample(m, a.x.data(), a.hint.data(), s.phi.data(), s.gradPhi.data(), velocity ? s.u.data() : nullptr);
        if (velocity && flow && flow->size() == n)
            for (std::size_t k = 0; k < m; ++k) s.u[k] += (*flow)[active[k]];
        s.psi.assign(m, std::numeric_limits<Scalar>::infinity());
        s.gradPsi.assign(m, Vec3::Zero());
        if (solids) solid->sample(m, a.x.data(), a.hint.data(), s.psi.data(), s.gradPsi.data());
        s.wall.assign(m, std::numeric_limits<Scalar>::infinity());
        s.gradWall.assign(m, Vec3::Zero());
        // Classes with nothing covering the sphere: the centre rule, and the
        // surface weight W(phi / r).
        s.submerged.resize(m);
        s.surfaceWeight.assign(m, 0);
        for (std::size_t k = 0; k < m; ++k)
        {
            const Scalar ph = s.phi[k], r = a.r[k];
            s.submerged[k] = submergedFraction(ph, r);
            a.cls[k] = ph < -r ? BubbleClass::liquid : ph <= r ? BubbleClass::surface : BubbleClass::air;
            if (a.cls[k] == BubbleClass::surface) s.surfaceWeight[k] = surfaceWindow(ph, r);
        }
        // The steps proposed for this round: the film friction looks ahead
        // over each (ForceInput::lookaheads).
        std::vector<Scalar> proposed(m);
        for (std::size_t k = 0; k < m; ++k) proposed[k] = std::min({left[active[k]], hNext[active[k]], p.maxStep});
        ForceInput in{a, none, s, p, a.V0, 0};
        in.lookaheads = &proposed;
        computeForces(in, f);
        std::vector<std::int32_t> still;
        for (std::size_t k = 0; k < m; ++k)
        {
            const auto i = active[k];
            const Scalar mass = inertialMass(p, a.V0[k], s.submerged[k]);
            // The surface: the limit of StepLimits along its normal.
            const Scalar gn = s.gradPhi[k].norm(), r = a.r[k];
            const bool near = std::isfinite(s.phi[k]) && gn > 0 && std::isfinite(p.maxDisplacement);
            const Vec3 nrm = near ? Vec3(s.gradPhi[k] / gn) : Vec3::Zero();
            const Scalar allowance = p.maxDisplacement * r + std::max<Scalar>(0, std::abs(s.phi[k]) - r);
            Scalar h = std::min({left[i], hNext[i], p.maxStep});
            if (left[i] - h < 1e-3 * h) h = left[i];
            Vec3 dv = Vec3::Zero();
            for (int tries = 0; tries < 20; ++tries)
            {
                const Mat3 A = mass * Mat3::Identity() - h * f.dfdv[k] - h * h * f.dfdx[k];
                dv = A.ldlt().solve(h * (f.f[k] + h * (f.dfdx[k] * a.v[k])));
                if (!dv.allFinite()) dv.setZero();
                if (!near || h * std::abs((a.v[k] + dv).dot(nrm)) <= allowance || h <= p.minStep) break;
                h = std::max(p.minStep, 0.5 * h);
            }
            lone.dv[i] = dv;
            lone.v[i] = a.v[k] + dv;
            lone.x[i] += h * lone.v[i];
            lone.hint[i] = a.hint[k];
            lone.cls[i] = a.cls[k];
            if (a.cls[k] != BubbleClass::liquid) lone.age[i] += h;
            if (s.psi[k] < r) lone.touchedSolid[i] = 1;
            left[i] -= h;
            hNext[i] = std::min(p.maxStep, 2 * h);
            ++rep.steps;
            if (left[i] > 1e-12 * dt) still.push_back(i);
        }
        active.swap(still);
    }
    return rep;
}

} // namespace froth
