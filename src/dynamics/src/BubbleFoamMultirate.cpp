// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Multirate sub-steps (method.md §5): where the limits of a few bubbles
// (froth/StepLimits.h) would cut the step of the whole foam, the foam takes
// the longer step and those few, the fast region, take it again in shorter
// steps of their own.  Their neighbours move over it as the foam's step
// moved them, at the velocities that step gave them (a first-order
// partition: the neighbours felt the fast bubbles as they were at the
// step's start).  A region's own steps need the contacts only, not the
// volumes: they take them from the spheres' overlaps (makeOverlapGeometry)
// and the flow the bubbles induce from the whole foam at the step's start;
// the foam's volume correction after the step corrects the region with the
// rest.
#include "froth/BubbleFoam.h"

#include <algorithm>
#include <unordered_map>

namespace froth {

namespace {
// A fast region holds at most this share of the foam proper: beyond it the
// whole foam takes the shorter step (the region's own steps would cost
// about as much as the foam's).
constexpr Scalar maxFastShare = 0.1;
// Below this many bubbles there is nothing to gain.
constexpr std::size_t minFastFoam = 256;
// Its own steps: every limit must hold at a step this many times shorter.
constexpr Scalar maxFastSteps = 16;
} // namespace

std::size_t BubbleFoam::maxFastBubbles() const
{
    const bool multirate = p_.multirate && pinned_.empty() && p_.integrator == Integrator::implicitEuler &&
                           b_.size() >= minFastFoam;
    return multirate ? std::size_t(maxFastShare * Scalar(b_.size())) : 0;
}

bool BubbleFoam::fastRegion(Scalar h, const Vector& dv)
{
    const std::size_t most = maxFastBubbles();
    if (most == 0) return false;
    fast_.assign(b_.size(), 0);
    const std::size_t count = limits_.failing(b_.v, dv, 1, h, 1, false, fast_);
    const Scalar k = 1 / maxFastSteps;
    if (count == 0 || count > most || !limits_.fits(b_.v, dv, k, k * h, 1))
    {
        fast_.clear();
        return false;
    }
    fastFirst_ = h * limits_.factor(b_.v, dv, 1, h, 0.9, {0.5, 0.35, 0.25, 0.18, 0.125, 0.09, k});
    return true;
}

void BubbleFoam::advanceFast(const LiquidField* liquid, const SolidField* solid, Scalar h, const std::vector<Vec3>& x0,
                             const std::vector<Vec3>& v0, StepStats& st)
{
    const std::size_t n = b_.size();
    // The region: the fast bubbles and those they touch, which answer their
    // pushes within the region's steps (1), and every neighbour these may
    // meet over the step (2): those in contact, and the others whose gap the
    // two could close at the larger of their speeds before and after it,
    // with the limits' allowance.
    std::vector<std::uint8_t> role(fast_);
    for (const auto& [i, j] : topo_.contacts)
        if (fast_[i] != fast_[j]) role[fast_[i] ? j : i] = 1;
    const std::vector<std::uint8_t> free(role);
    auto reach = [&](std::int32_t i) { return h * std::max(v0[i].norm(), b_.v[i].norm()); };
    auto consider = [&](std::int32_t i, std::int32_t j, bool contact) {
        if (free[i] == free[j]) return;
        const std::int32_t o = free[i] ? j : i;
        if (role[o]) return;
        const Scalar gap = (x0[i] - x0[j]).norm() - b_.r[i] - b_.r[j];
        if (!contact && gap > reach(i) + reach(j) + p_.maxDisplacement * std::min(b_.r[i], b_.r[j])) return;
        role[o] = 2;
    };
    for (const auto& [i, j] : topo_.contacts) consider(i, j, true);
    for (const auto& [i, j] : topo_.weakNeighbours) consider(i, j, false);
    std::vector<std::int32_t> idx;
    for (std::size_t i = 0; i < n; ++i)
        if (role[i]) idx.push_back(std::int32_t(i));
    Bubbles region;
    region.reserve(idx.size());
    std::vector<std::uint8_t> pinned(idx.size());
    std::vector<Vec3> velocity(idx.size(), Vec3::Zero());
    std::vector<WallNormals> normals;
    std::vector<Vec3> flow;
    const bool withFlow = flow_.size() == n;
    const bool withNormals = wallNormals_.size() == n;
    BubbleId nextId = 0;
    for (std::size_t k = 0; k < idx.size(); ++k)
    {
        const auto i = std::size_t(idx[k]);
        region.append(b_, i);
        region.x[k] = x0[i];
        pinned[k] = role[i] == 2;
        // The neighbours at the velocity the step gave them, the fast
        // bubbles at the one they started with.
        if (pinned[k]) velocity[k] = b_.v[i];
        region.v[k] = pinned[k] ? b_.v[i] : v0[i];
        if (withNormals) normals.push_back(wallNormals_[i]);
        if (withFlow) flow.push_back(flow_[i]);
        nextId = std::max(nextId, b_.id[i] + 1);
    }
    // A foam of its own over the step: contacts from the overlaps, no
    // volume correction, bursting, lone bubbles or regions of its own.
    Parameters q = p_;
    q.multirate = false;
    q.loneBubbles = false;
    q.volumeCorrection = 0;
    q.measureVolumes = false;
    q.burstRate = 0;
    q.hangingTime = 0;
    q.maxStep = h;
    // The flow the whole foam induced at the step's start: the region's
    // bubbles alone would miss the part of those around it.
    q.inducedFlow = withFlow ? 0 : q.inducedFlow;
    BubbleFoam own(q, makeOverlapGeometry(h));
    own.splitClusters_ = false;
    State s;
    s.bubbles = std::move(region);
    s.counters.injected = s.bubbles.size();
    s.step = step_;
    s.nextId = nextId;
    s.time = time_;
    s.nextStep = fastFirst_;
    s.lastStep = lastStep_;
    s.wallNormals = std::move(normals);
    own.restore(s);
    own.pinned_ = std::move(pinned);
    own.pinnedVelocity_ = std::move(velocity);
    own.givenFlow_ = std::move(flow);
    const StepStats o = own.advance(liquid, solid, h);
    ++st.fastRegions;
    st.fastSteps += std::size_t(o.substeps);
    st.pcgIterations += o.pcgIterations;
    st.pcgConverged &= o.pcgConverged;
    PhaseTimes t = o.seconds;
    t.total = 0;
    st.seconds.add(t);
    // The fast bubbles as they arrived; the neighbours as the step moved
    // them.  (A region's foam removes none: no bursting, no merging.)
    const Bubbles& after = own.bubbles();
    std::unordered_map<BubbleId, std::size_t> at;
    for (std::size_t k = 0; k < after.size(); ++k) at.emplace(after.id[k], k);
    for (const auto i : idx)
    {
        if (role[i] == 2) { ++st.fastNeighbours; continue; }
        ++st.fastBubbles;
        const auto it = at.find(b_.id[i]);
        if (it == at.end()) continue;
        const std::size_t k = it->second;
        b_.x[i] = after.x[k];
        b_.v[i] = after.v[k];
        b_.dv[i] = after.dv[k];
        b_.hint[i] = after.hint[k];
        b_.touchedSolid[i] = after.touchedSolid[k];
    }
}

} // namespace froth
