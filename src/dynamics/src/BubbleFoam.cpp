// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
#include "froth/BubbleFoam.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <initializer_list>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "froth/Bursting.h"
#include "froth/Classification.h"
#include "froth/ForceTable.h"
#include "froth/Random.h"
#include "froth/SpatialOrder.h"
#include "froth/VolumeCorrection.h"
#include "PhaseTimer.h"

namespace froth {

namespace {
constexpr Scalar inf = std::numeric_limits<Scalar>::infinity();
// Bubbles are stored in a spatial order (froth/SpatialOrder.h), re-sorted
// every reorderInterval sub-steps: a foam moves less than a radius in that
// many, so the order decays slowly, and the sort (about 1 % of a sub-step at
// 1M bubbles) is paid once per interval.  Below reorderMinBubbles the state
// fits in the cache and the order is left as injected.
constexpr std::uint64_t reorderInterval = 32;
constexpr std::size_t reorderMinBubbles = 8192;
} // namespace

void WallNormals::add(const Vec3& nn)
{
    // Orthonormal set (Gram-Schmidt); a normal in the span adds nothing.
    Vec3 u = nn;
    for (int k = 0; k < count; ++k) u -= u.dot(n[k]) * n[k];
    const Scalar l = u.norm();
    if (count < 3 && l > 0.1) n[count++] = u / l;
}

void PhaseTimes::add(const PhaseTimes& o)
{
    geometry += o.geometry; sampling += o.sampling; classification += o.classification;
    forces += o.forces; assembly += o.assembly; solve += o.solve; walls += o.walls;
    volume += o.volume; topology += o.topology; lone += o.lone; total += o.total;
    fast += o.fast;
}

BubbleFoam::BubbleFoam(const Parameters& p, std::unique_ptr<Geometry> geometry) : p_(p), geometry_(std::move(geometry))
{
    p_.validate();
    if (!geometry_) throw InvalidInput("BubbleFoam: geometry must not be null");
    directions_ = sphereDirections(p_.sphereSamples);
    hNext_ = p_.maxStep;
}

void BubbleFoam::setParameters(const Parameters& p)
{
    p.validate();
    p_ = p;
    directions_ = sphereDirections(p_.sphereSamples);
    hNext_ = std::min(hNext_, p_.maxStep);
}

FieldNeeds BubbleFoam::needs() const
{
    FieldNeeds n;
    n.liquid = true; // phi decides the class and the submerged fraction
    n.liquidVelocity = p_.dragCoefficient > 0;
    n.sphereSamples = p_.weakAttraction > 0 || p_.liquidAdhesion > 0 || p_.solidAttraction > 0 || p_.burstRate > 0;
    n.solid = p_.walls || (p_.burstRate > 0 && p_.wallBurstFactor != 1);
    for (const ForceModel& m : forceModels()) n.solid = n.solid || (m.needsSolid && m.enabled(p_));
    return n;
}

std::vector<BubbleId> BubbleFoam::inject(const std::vector<Vec3>& x, const std::vector<Vec3>& v,
                                   const std::vector<Scalar>& r, const std::vector<Hint>* hints)
{
    const std::size_t n = x.size();
    if (v.size() != n || r.size() != n || (hints && hints->size() != n))
        throw InvalidInput("inject: positions, velocities, radii (and hints) must have the same length");
    for (std::size_t k = 0; k < n; ++k)
    {
        std::ostringstream s;
        s << "inject: bubble " << k << ": ";
        if (!x[k].allFinite()) throw InvalidInput(s.str() + "position is not finite");
        if (!v[k].allFinite()) throw InvalidInput(s.str() + "velocity is not finite");
        if (!(r[k] > 0) || !std::isfinite(r[k]))
        {
            s << "radius = " << r[k] << " must be positive and finite";
            throw InvalidInput(s.str());
        }
    }
    std::vector<BubbleId> ids(n);
    b_.reserve(b_.size() + n);
    for (std::size_t k = 0; k < n; ++k)
    {
        ids[k] = nextId_++;
        b_.push(ids[k], x[k], v[k], r[k], 4.0 / 3.0 * pi * r[k] * r[k] * r[k], hints ? (*hints)[k] : -1);
    }
    counters_.injected += n;
    topoValid_ = false;
    return ids;
}

BubbleId BubbleFoam::inject(const Vec3& x, const Vec3& v, Scalar r, Hint hint)
{
    std::vector<Hint> h{hint};
    return inject(std::vector<Vec3>{x}, std::vector<Vec3>{v}, std::vector<Scalar>{r}, &h)[0];
}

std::ptrdiff_t BubbleFoam::indexOf(BubbleId id) const
{
    // Not sorted by id: the foam keeps a spatial order.
    auto it = std::find(b_.id.begin(), b_.id.end(), id);
    return it != b_.id.end() ? it - b_.id.begin() : -1;
}

std::size_t BubbleFoam::remove(const std::vector<BubbleId>& ids, Removal why)
{
    if (why != Removal::left && why != Removal::killed)
        throw InvalidInput("remove: reason must be 'left' or 'killed' (burst and merged are the foam's own)");
    const std::unordered_set<BubbleId> gone(ids.begin(), ids.end());
    std::vector<std::uint8_t> keep(b_.size(), 1);
    std::size_t n = 0;
    for (std::size_t i = 0; i < b_.size(); ++i)
        if (gone.count(b_.id[i])) { keep[i] = 0; ++n; }
    if (!n) return 0;
    (why == Removal::left ? counters_.left : counters_.killed) += n;
    removeIndices(keep);
    return n;
}

void BubbleFoam::removeIndices(const std::vector<std::uint8_t>& keep)
{
    if (foamPlace_.size() == keep.size())
    {
        // Inside a split sub-step: the removed bubbles' places go with them.
        std::size_t m = 0;
        for (std::size_t i = 0; i < keep.size(); ++i)
            if (keep[i]) foamPlace_[m++] = foamPlace_[i];
        foamPlace_.resize(m);
    }
    // Remap the topology instead of rebuilding it (removal does not move anyone).
    if (topoValid_)
    {
        std::vector<std::int32_t> to(b_.size(), -1);
        std::int32_t k = 0;
        for (std::size_t i = 0; i < b_.size(); ++i)
            if (keep[i]) to[i] = k++;
        auto remap = [&](auto& pairs) {
            std::size_t m = 0;
            for (const auto& [i, j] : pairs)
                if (to[i] >= 0 && to[j] >= 0) pairs[m++] = {to[i], to[j]};
            pairs.resize(m);
        };
        remap(topo_.contacts);
        remap(topo_.weakNeighbours);
        topo_.approaching.clear();
        // The cells of a removed bubble's neighbours grow: their volumes
        // and films are measured again.
        topo_.volumes.clear();
        topo_.hasVolumes = false;
        topo_.filmAreas.clear();
        topo_.hasFilms = false;
        measuredRadii_.clear();
        std::size_t m = 0;
        for (auto h : topo_.hidden)
            if (to[h] >= 0) topo_.hidden[m++] = to[h];
        topo_.hidden.resize(m);
    }
    // Per-bubble samples of this step follow their bubbles (statistics).
    auto squeeze = [&](auto& a) {
        if (a.size() != keep.size()) { a.clear(); return; }
        std::size_t m = 0;
        for (std::size_t i = 0; i < keep.size(); ++i)
            if (keep[i]) a[m++] = a[i];
        a.resize(m);
    };
    squeeze(s_.phi); squeeze(s_.psi); squeeze(s_.gradPhi); squeeze(s_.gradPsi); squeeze(s_.u);
    squeeze(s_.wall); squeeze(s_.gradWall);
    squeeze(s_.submerged); squeeze(s_.surfaceWeight); squeeze(exposed_);
    if (wallNormals_.size() == keep.size())
    {
        std::size_t m = 0;
        for (std::size_t i = 0; i < keep.size(); ++i)
            if (keep[i]) wallNormals_[m++] = wallNormals_[i];
        wallNormals_.resize(m);
    }
    else wallNormals_.clear();
    b_.compact(keep);
}

BubbleFoam::State BubbleFoam::state() const
{
    const bool carried = topoValid_ && measuredRadii_.size() == b_.size();
    return State{b_, counters_, step_, nextId_, time_, hNext_, lastStep_,
                 wallNormals_.size() == b_.size() ? wallNormals_ : std::vector<WallNormals>(),
                 carried ? measuredRadii_ : std::vector<Scalar>()};
}

void BubbleFoam::restore(const State& s)
{
    s.bubbles.check("restore");
    {
        std::vector<BubbleId> ids(s.bubbles.id);
        std::sort(ids.begin(), ids.end());
        if (std::adjacent_find(ids.begin(), ids.end()) != ids.end()) throw InvalidInput("restore: bubble ids must be unique");
        if (!ids.empty() && ids.back() >= s.nextId) throw InvalidInput("restore: nextId must exceed every bubble id");
    }
    if (s.counters.injected != s.bubbles.size() + s.counters.removed())
        throw InvalidInput("restore: counters do not balance (injected != alive + removed)");
    if (!std::isfinite(s.time)) throw InvalidInput("restore: time must be finite");
    if (!s.wallNormals.empty() && s.wallNormals.size() != s.bubbles.size())
        throw InvalidInput("restore: wall normals must be one per bubble, or none");
    if (!s.measuredRadii.empty() && s.measuredRadii.size() != s.bubbles.size())
        throw InvalidInput("restore: measured radii must be one per bubble, or none");
    for (const Scalar r : s.measuredRadii)
        if (!(r > 0) || !std::isfinite(r)) throw InvalidInput("restore: measured radii must be positive and finite");
    for (const WallNormals& w : s.wallNormals)
    {
        bool unit = w.count >= 0 && w.count <= 3;
        for (int k = 0; unit && k < w.count; ++k) unit = std::abs(w.n[k].norm() - 1) < 1e-6;
        if (!unit) throw InvalidInput("restore: wall normals must be at most 3 unit vectors");
    }
    b_ = s.bubbles;
    counters_ = s.counters;
    step_ = s.step;
    nextId_ = s.nextId;
    time_ = s.time;
    hNext_ = s.nextStep > 0 ? std::min(s.nextStep, p_.maxStep) : p_.maxStep;
    lastStep_ = s.lastStep > 0 && std::isfinite(s.lastStep) ? s.lastStep : 0;
    topoValid_ = false;
    s_ = BubbleSamples();
    exposed_.clear();
    wallNormals_ = s.wallNormals;
    measuredRadii_.clear();
    if (!s.measuredRadii.empty()) remeasure(s.measuredRadii);
}

StepStats BubbleFoam::advanceTo(const LiquidField* liquid, const SolidField* solid, Scalar t)
{
    if (!std::isfinite(t)) throw InvalidInput("advanceTo: time must be finite");
    if (t <= time_) { StepStats s; s.time = time_; s.total = counters_; s.alive = b_.size(); return s; }
    return advance(liquid, solid, t - time_);
}

StepStats BubbleFoam::advance(const LiquidField* liquid, const SolidField* solid, Scalar dt)
{
    if (!(dt > 0) || !std::isfinite(dt))
    {
        std::ostringstream s;
        s << "advance: dt = " << dt << " must be positive and finite";
        throw InvalidInput(s.str());
    }
    const auto t0 = std::chrono::steady_clock::now();
    StepStats st;
    const Counters before = counters_;
    // Bubbles lone over the whole interval take their own steps over it,
    // outside every sub-step of the rest (froth/LoneBubbles.h); the others
    // are split again at each sub-step.
    measuredPassesDue_ = false;
    geometry_->startAdvance();
    const bool splitting = p_.loneBubbles && p_.integrator == Integrator::implicitEuler;
    IntervalLone apart;
    if (splitting && b_.size() > 1) splitLoneInterval(liquid, solid, dt, apart, st);
    // The foam proper's pairs at its last sub-step (the merges below may
    // drop a geometry whose bubbles they renumber).
    std::size_t contacts = topo_.contacts.size(), weak = topo_.weakNeighbours.size(), hidden = topo_.hidden.size();
    Scalar left = dt;
    while (left > 1e-12 * dt)
    {
        // The rest of the interval in equal steps no longer than the
        // controller's: no sliver at its end.
        Scalar h = std::min(p_.maxStep, hNext_);
        if (h < left) h = left / std::ceil(left / h * (1 - 1e-9));
        else h = left;
        // Lone bubbles over this sub-step take their own steps
        // (froth/LoneBubbles.h); the foam proper sub-steps together.
        if (b_.size() >= reorderMinBubbles && step_ % reorderInterval == 0) reorder();
        Bubbles lone;
        if (splitting && b_.size() > 1) splitLone(liquid, solid, h, lone, foamPlace_, lonePlace_, loneFlow_, st);
        h = substep(liquid, solid, h, st);
        contacts = topo_.contacts.size();
        weak = topo_.weakNeighbours.size();
        hidden = topo_.hidden.size();
        if (!lone.empty()) advanceLone(liquid, solid, h, lone, st);
        foamPlace_.clear();
        lonePlace_.clear();
        left -= h;
    }
    // Many bubbles apart: the next interval splits them off again, and a
    // geometry with them would serve nothing; the passes measure the foam
    // proper.
    if (Scalar(apart.bubbles.size()) > maxKeptLoneShare * Scalar(b_.size() + apart.bubbles.size()))
        finishVolumes(solid, false, st);
    if (!apart.bubbles.empty()) mergeLoneInterval(liquid, solid, dt, apart, st);
    finishVolumes(solid, true, st);
    st.dt = dt;
    st.time = time_;
    st.total = counters_;
    st.delta.injected = counters_.injected - before.injected;
    st.delta.burst = counters_.burst - before.burst;
    st.delta.merged = counters_.merged - before.merged;
    st.delta.left = counters_.left - before.left;
    st.delta.killed = counters_.killed - before.killed;
    st.alive = b_.size();
    st.liquid = st.surface = st.air = 0;
    for (auto c : b_.cls) (c == BubbleClass::liquid ? st.liquid : c == BubbleClass::surface ? st.surface : st.air)++;
    st.maxSpeed = 0;
    st.kineticEnergy = 0;
    for (std::size_t i = 0; i < b_.size(); ++i)
    {
        const Scalar s = i < s_.submerged.size() ? s_.submerged[i] : 0;
        st.maxSpeed = std::max(st.maxSpeed, b_.v[i].norm());
        st.kineticEnergy += 0.5 * inertialMass(p_, b_.V0[i], s) * b_.v[i].squaredNorm();
    }
    // The foam proper's, and the clusters' apart (added as they merged).
    st.contacts += contacts;
    st.weakNeighbours += weak;
    st.hidden += hidden;
    st.seconds.total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return st;
}

void BubbleFoam::reorder()
{
    if (!pinned_.empty()) return; // a fast region's own foam keeps its order

    const std::vector<std::int32_t> order = spatialOrder(b_.x);
    if (isIdentity(order)) return;
    b_.permute(order);
    if (wallNormals_.size() == order.size()) applyOrder(wallNormals_, order);
    // The geometry of the last sub-step stays valid under new indices.
    if (topoValid_)
    {
        if (measuredRadii_.size() == order.size()) applyOrder(measuredRadii_, order);
        std::vector<std::int32_t> to(order.size());
        for (std::size_t k = 0; k < order.size(); ++k) to[order[k]] = std::int32_t(k);
        topo_.renumber(to);
    }
}

} // namespace froth
