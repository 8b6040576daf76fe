// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
#include "froth/LoneBubbles.h"

#include <algorithm>
#include <cmath>
#include <array>
#include <cstdint>
#include <vector>

#include "froth/Forces.h"

namespace froth {

namespace {

// Squared distance between the segments [p0, p1] and [q0, q1].
Scalar segmentDistance2(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1)
{
    const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
    const Scalar a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    Scalar s = 0, t = 0;
    if (a <= 1e-300 && e <= 1e-300) return r.squaredNorm();
    if (a <= 1e-300) t = std::clamp(f / e, 0.0, 1.0);
    else
    {
        const Scalar c = d1.dot(r);
        if (e <= 1e-300) s = std::clamp(-c / a, 0.0, 1.0);
        else
        {
            const Scalar b = d1.dot(d2), den = a * e - b * b;
            s = den > 0 ? std::clamp((b * f - c * e) / den, 0.0, 1.0) : 0.0;
            t = (b * s + f) / e;
            if (t < 0) { t = 0; s = std::clamp(-c / a, 0.0, 1.0); }
            else if (t > 1) { t = 1; s = std::clamp((b - c) / a, 0.0, 1.0); }
        }
    }
    return (p0 + s * d1 - (q0 + t * d2)).squaredNorm();
}

// A uniform grid of cells, each the head of a list of the bubbles whose
// capsules reach into it: one open-addressed table and two flat arrays, no
// allocation per cell (a hash map of vectors spent most of the search in
// the allocator).
class CellLists
{
public:
    explicit CellLists(std::size_t entries)
    {
        std::size_t cap = 16;
        while (cap < 2 * entries) cap <<= 1;
        keys_.assign(cap, empty);
        head_.assign(cap, -1);
        mask_ = cap - 1;
        next_.reserve(entries);
        member_.reserve(entries);
    }
    void add(std::uint64_t key, std::int32_t i)
    {
        std::size_t h = std::size_t((key * 0x9E3779B97F4A7C15ull) >> 20) & mask_;
        while (keys_[h] != empty && keys_[h] != key) h = (h + 1) & mask_;
        keys_[h] = key;
        next_.push_back(head_[h]);
        member_.push_back(i);
        head_[h] = std::int32_t(member_.size() - 1);
    }
    /// f(i, j) for every two bubbles that share a cell (once per cell).
    template <class F>
    void forEachPair(F&& f) const
    {
        for (std::size_t h = 0; h < keys_.size(); ++h)
            for (std::int32_t m = head_[h]; m >= 0; m = next_[m])
                for (std::int32_t q = next_[m]; q >= 0; q = next_[q]) f(member_[m], member_[q]);
    }

private:
    static constexpr std::uint64_t empty = ~std::uint64_t(0); // keys use 63 bits
    std::vector<std::uint64_t> keys_;
    std::vector<std::int32_t> head_, next_, member_;
    std::size_t mask_ = 0;
};

} // namespace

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
    const Scalar cell = 2 * rmax;
    auto idx = [&](Scalar c) { return long(std::floor(c / cell)); };
    auto key = [](long i, long j, long k) {
        return (std::uint64_t(i & 0x1FFFFF) << 42) | (std::uint64_t(j & 0x1FFFFF) << 21) | std::uint64_t(k & 0x1FFFFF);
    };
    // Each capsule's cells (a box of them; one that sweeps far is not lone).
    std::vector<Vec3> end(n);
    std::vector<std::array<long, 6>> box(n);
    std::vector<std::uint8_t> placed(n, 0);
    std::size_t entries = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        end[i] = b.x[i] + (e[i] - frame) * dt;
        const Vec3 lo = b.x[i].cwiseMin(end[i]) - Vec3::Constant(R[i]), hi = b.x[i].cwiseMax(end[i]) + Vec3::Constant(R[i]);
        if (!lo.allFinite() || !hi.allFinite()) continue;
        box[i] = {idx(lo.x()), idx(hi.x()), idx(lo.y()), idx(hi.y()), idx(lo.z()), idx(hi.z())};
        const long cells = (box[i][1] - box[i][0] + 1) * (box[i][3] - box[i][2] + 1) * (box[i][5] - box[i][4] + 1);
        if (cells > 4096) { candidate[i] = 0; continue; } // sweeps far: not lone
        placed[i] = 1;
        entries += std::size_t(cells);
    }
    CellLists grid(entries);
    for (std::size_t i = 0; i < n; ++i)
        if (placed[i])
            for (long a = box[i][0]; a <= box[i][1]; ++a)
                for (long c = box[i][2]; c <= box[i][3]; ++c)
                    for (long k = box[i][4]; k <= box[i][5]; ++k) grid.add(key(a, c, k), std::int32_t(i));
    if (maxGroup <= 1)
    {
        for (std::size_t i = 0; i < n; ++i) lone[i] = candidate[i];
        grid.forEachPair([&](std::int32_t i, std::int32_t j) {
            if (!lone[i] && !lone[j]) return;
            const Scalar reach = R[i] + R[j];
            if (segmentDistance2(b.x[i], end[i], b.x[j], end[j]) < reach * reach) lone[i] = lone[j] = 0;
        });
        for (std::size_t i = 0; i < n; ++i)
            if (lone[i]) group[i] = std::int32_t(i);
        return group;
    }
    // Groups: the connected components of the capsules that meet (a pair
    // with a candidate in it; two others are in the foam proper anyway).
    std::vector<std::int32_t> parent(n);
    for (std::size_t i = 0; i < n; ++i) parent[i] = std::int32_t(i);
    auto root = [&](std::int32_t i) {
        while (parent[i] != i) i = parent[i] = parent[parent[i]];
        return i;
    };
    grid.forEachPair([&](std::int32_t i, std::int32_t j) {
        if (!candidate[i] && !candidate[j]) return;
        const auto a = root(i), c = root(j);
        if (a == c) return;
        const Scalar reach = R[i] + R[j];
        if (segmentDistance2(b.x[i], end[i], b.x[j], end[j]) < reach * reach) parent[std::max(a, c)] = std::min(a, c);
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
                              Scalar dt)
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
