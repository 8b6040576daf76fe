// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// The lone bubbles of an advance and of each of its sub-steps, split off the
// foam proper, advanced on their own and merged back in the foam's order
// (froth/LoneBubbles.h, method.md §5 multirate).
#include "froth/BubbleFoam.h"

#include <algorithm>
#include <unordered_map>

#include "froth/Bursting.h"
#include "froth/InducedFlow.h"
#include "froth/Random.h"
#include "froth/SpatialOrder.h"
#include "PhaseTimer.h"

namespace froth {

namespace {
// Clusters apart take their own steps as foams of their own; beyond this
// many bubbles a cluster stays in the foam proper (its own triangulation and
// solve would save nothing).
constexpr std::size_t maxCluster = 64;

// The bubbles of b at the indices idx, and back.
Bubbles gather(const Bubbles& b, const std::vector<std::int32_t>& idx)
{
    Bubbles a;
    a.reserve(idx.size());
    for (const auto i : idx) a.append(b, std::size_t(i));
    return a;
}
void scatter(const Bubbles& a, std::size_t k, Bubbles& b, std::size_t i)
{
    b.x[i] = a.x[k]; b.v[i] = a.v[k]; b.r[i] = a.r[k]; b.V0[i] = a.V0[k]; b.hint[i] = a.hint[k];
    b.age[i] = a.age[k]; b.cls[i] = a.cls[k]; b.touchedSolid[i] = a.touchedSolid[k]; b.dv[i] = a.dv[k];
}
} // namespace

void BubbleFoam::splitLone(const LiquidField* liquid, const SolidField* solid, Scalar dt, Bubbles& lone,
                           std::vector<std::int32_t>& foamPlace, std::vector<std::int32_t>& lonePlace,
                           std::vector<Vec3>& loneFlow, StepStats& st, std::size_t maxGroup,
                           std::vector<std::int32_t>* groups)
{
    PhaseTimer timer(st.seconds.lone);
    const std::size_t n = b_.size();
    // The samples at the centres, kept for the foam proper's sub-step
    // (sampleCentres), which would take them again at the same places.
    CentreSamples& c = centres_;
    const bool same = c.x.size() == n && c.x == b_.x && c.liquid == (liquid != nullptr) &&
                      c.solid == (solid && needs().solid);
    if (!same)
    {
        c.liquid = liquid != nullptr;
        c.solid = solid && needs().solid;
        c.phi.assign(c.liquid ? n : 0, 0);
        c.gradPhi.assign(c.liquid ? n : 0, Vec3::Zero());
        c.u.assign(c.liquid && p_.dragCoefficient > 0 ? n : 0, Vec3::Zero());
        if (liquid && n)
            liquid->sample(n, b_.x.data(), b_.hint.data(), c.phi.data(), c.gradPhi.data(), c.u.empty() ? nullptr : c.u.data());
        c.wall.assign(c.solid ? n : 0, 0);
        c.gradWall.assign(c.solid ? n : 0, Vec3::Zero());
        if (c.solid && n) solid->sampleContainer(n, b_.x.data(), b_.hint.data(), c.wall.data(), c.gradWall.data());
        c.x = b_.x;
    }
    // The flow the bubbles induce follows their velocities: taken anew at
    // each split.  The search sees each bubble's liquid with it.
    if (c.u.empty()) c.flow.clear();
    else inducedFlow(b_, c.phi, c.u, p_.inducedFlow, c.flow);
    std::vector<Vec3> liquidVelocity = c.u;
    for (std::size_t i = 0; i < c.flow.size(); ++i) liquidVelocity[i] += c.flow[i];
    loneFlow.clear();
    const std::vector<std::int32_t> group = findApartGroups(b_, p_, c.phi, c.wall, liquidVelocity, dt, maxGroup);
    std::vector<std::uint8_t> isLone(n);
    for (std::size_t i = 0; i < n; ++i) isLone[i] = group[i] >= 0;
    if (groups)
    {
        groups->clear();
        for (std::size_t i = 0; i < n; ++i)
            if (isLone[i]) groups->push_back(group[i]);
    }
    // The foam proper keeps its order (a subsequence of the foam's), so that
    // an unchanged split keeps the kept triangulation; the merge puts every
    // bubble back at its place, so that the foam's order (which the cloud
    // writes and a restart reads) does not depend on the split.
    if (std::none_of(isLone.begin(), isLone.end(), [](std::uint8_t k) { return k; })) return;
    // A geometry carried from the last interval's volume passes serves the
    // foam as it is, with its lone bubbles: split few of them off and it
    // goes.  At most a tenth of the foam (a fast region's share) stays in
    // its step instead.
    if (topoValid_ && !measuredRadii_.empty() &&
        Scalar(std::count(isLone.begin(), isLone.end(), std::uint8_t(1))) <= maxKeptLoneShare * Scalar(n))
    {
        if (groups) groups->clear();
        return;
    }
    for (std::size_t i = 0; i < c.flow.size(); ++i)
        if (isLone[i]) loneFlow.push_back(c.flow[i]);
    {
        std::vector<std::uint8_t> keepSamples(n);
        for (std::size_t i = 0; i < n; ++i) keepSamples[i] = !isLone[i];
        auto squeeze = [&](auto& a) {
            if (a.size() != n) return;
            std::size_t m = 0;
            for (std::size_t i = 0; i < n; ++i)
                if (keepSamples[i]) a[m++] = a[i];
            a.resize(m);
        };
        squeeze(c.x); squeeze(c.phi); squeeze(c.gradPhi); squeeze(c.u); squeeze(c.flow); squeeze(c.wall);
        squeeze(c.gradWall);
    }
    topoValid_ = false;
    std::vector<std::uint8_t> keep(n);
    foamPlace.clear();
    lonePlace.clear();
    for (std::size_t i = 0; i < n; ++i)
    {
        keep[i] = !isLone[i];
        (keep[i] ? foamPlace : lonePlace).push_back(std::int32_t(i));
    }
    lone = b_;
    lone.compact(isLone);
    b_.compact(keep);
    if (wallNormals_.size() == n)
    {
        std::size_t m = 0;
        for (std::size_t i = 0; i < n; ++i)
            if (keep[i]) wallNormals_[m++] = wallNormals_[i];
        wallNormals_.resize(m);
    }
    else wallNormals_.clear();
    s_ = BubbleSamples();
    exposed_.clear();
}

void BubbleFoam::advanceLone(const LiquidField* liquid, const SolidField* solid, Scalar dt, Bubbles& lone, StepStats& st)
{
    PhaseTimer timer(st.seconds.lone);
    const LoneReport rep = advanceLoneBubbles(lone, p_, liquid, solid, dt, &loneFlow_);
    st.lone = std::max(st.lone, rep.bubbles);
    st.loneSteps += rep.steps;
    const std::vector<std::uint8_t> keep = burstLone(lone, dt);
    // Merge back in the foam's order: both parts kept theirs, and the foam
    // proper's bubbles that burst or merged took their places with them.
    const Bubbles foam = std::move(b_);
    const std::vector<WallNormals> normals = std::move(wallNormals_);
    const bool withNormals = normals.size() == foam.size();
    b_ = Bubbles();
    b_.reserve(foam.size() + lone.size());
    wallNormals_.clear();
    std::vector<std::int32_t> foamTo(foam.size());
    // (Places known for both parts, as they are unless a split went wrong;
    // else the lone bubbles go after the foam proper.)
    const bool ordered = foamPlace_.size() == foam.size() && lonePlace_.size() == lone.size();
    std::size_t f = 0, l = 0;
    while (f < foam.size() || l < lone.size())
    {
        const bool takeLone = f == foam.size() || (ordered && l < lone.size() && lonePlace_[l] < foamPlace_[f]);
        if (takeLone)
        {
            if (keep[l]) { b_.append(lone, l); if (withNormals) wallNormals_.emplace_back(); }
            ++l;
        }
        else
        {
            foamTo[f] = std::int32_t(b_.size());
            b_.append(foam, f);
            if (withNormals) wallNormals_.push_back(normals[f]);
            ++f;
        }
    }
    // The last geometry's pairs follow their bubbles (its volumes do not);
    // an empty foam proper computed none: the older one goes.
    const std::int32_t nf = std::int32_t(foam.size());
    bool current = true;
    for (const auto* pairs : {&topo_.contacts, &topo_.weakNeighbours, &topo_.approaching})
        for (const auto& [i, j] : *pairs) current &= i < nf && j < nf;
    for (const auto h : topo_.hidden) current &= h < nf;
    if (!current) topo_.clear();
    for (auto* pairs : {&topo_.contacts, &topo_.weakNeighbours, &topo_.approaching})
        for (auto& [i, j] : *pairs) { i = foamTo[i]; j = foamTo[j]; }
    for (auto& h : topo_.hidden) h = foamTo[h];
    topo_.volumes.clear();
    topo_.filmAreas.clear();
    topo_.hasVolumes = topo_.hasFilms = false;
    topoValid_ = false;
    s_ = BubbleSamples();
    exposed_.clear();
}

std::vector<std::uint8_t> BubbleFoam::burstLone(const Bubbles& lone, Scalar dt)
{
    // Bursting over the whole advance (the hazard law does not depend on
    // how the interval is cut); nothing to coalesce with.  The draws have
    // a seed of their own, apart from the foam's per-step draws.
    std::vector<std::uint8_t> keep(lone.size(), 1);
    std::size_t burst = 0;
    // A lone air bubble touches nothing: it hangs (froth/Bursting.h).
    if (p_.hangingTime > 0)
        for (std::size_t i = 0; i < lone.size(); ++i)
            if (lone.cls[i] == BubbleClass::air &&
                uniform01(p_.seed ^ 0x48616E67ull, lone.id[i], step_) < hangingProbability(p_, dt))
            { keep[i] = 0; ++burst; }
    if (p_.burstRate > 0)
        for (std::size_t i = 0; i < lone.size(); ++i)
        {
            if (lone.cls[i] == BubbleClass::liquid || !keep[i]) continue;
            const Scalar P = burstProbability(p_, lone.r[i], lone.age[i] - dt, dt);
            if (uniform01(p_.seed ^ 0x4C6F6E65ull, lone.id[i], step_) < P) { keep[i] = 0; ++burst; }
        }
    counters_.burst += burst;
    return keep;
}

void BubbleFoam::splitLoneInterval(const LiquidField* liquid, const SolidField* solid, Scalar dt, IntervalLone& apart,
                                   StepStats& st)
{
    std::vector<std::int32_t> foamPlace;
    splitLone(liquid, solid, dt, apart.bubbles, foamPlace, apart.place, apart.flow, st,
              splitClusters_ ? maxCluster : 1, &apart.group);
    if (apart.bubbles.empty()) return;
    apart.lastStep = lastStep_;
    apart.size = foamPlace.size() + apart.place.size();
    apart.foamPlace.clear();
    apart.foamPlace.reserve(foamPlace.size());
    for (std::size_t i = 0; i < foamPlace.size(); ++i) apart.foamPlace.emplace(b_.id[i], foamPlace[i]);
}

void BubbleFoam::mergeLoneInterval(const LiquidField* liquid, const SolidField* solid, Scalar dt, IntervalLone& apart,
                                   StepStats& st)
{
    PhaseTimer timer(st.seconds.lone);
    Bubbles& lone = apart.bubbles;
    // The lone bubbles together, each cluster as a foam of its own.
    std::vector<std::int32_t> singles;
    std::vector<std::vector<std::int32_t>> clusters;
    {
        std::unordered_map<std::int32_t, std::size_t> at;
        std::vector<std::vector<std::int32_t>> members;
        for (std::size_t k = 0; k < lone.size(); ++k)
        {
            const auto [it, fresh] = at.emplace(apart.group[k], members.size());
            if (fresh) members.emplace_back();
            members[it->second].push_back(std::int32_t(k));
        }
        for (auto& m : members)
            if (m.size() == 1) singles.push_back(m[0]);
            else clusters.push_back(std::move(m));
    }
    std::vector<std::uint8_t> keep(lone.size(), 1);
    {
        Bubbles one = gather(lone, singles);
        std::vector<Vec3> flow;
        if (apart.flow.size() == lone.size())
            for (const auto k : singles) flow.push_back(apart.flow[k]);
        const LoneReport rep = advanceLoneBubbles(one, p_, liquid, solid, dt, &flow);
        st.lone = std::max(st.lone, rep.bubbles);
        st.loneSteps += rep.steps;
        const std::vector<std::uint8_t> survive = burstLone(one, dt);
        for (std::size_t k = 0; k < singles.size(); ++k)
        {
            scatter(one, k, lone, singles[k]);
            keep[singles[k]] = survive[k];
        }
    }
    const Scalar last = lastStep_;
    lastStep_ = apart.lastStep;
    for (const auto& m : clusters)
    {
        Bubbles cluster = gather(lone, m);
        std::vector<std::uint8_t> survive;
        advanceCluster(liquid, solid, dt, cluster, survive, st);
        for (std::size_t k = 0; k < m.size(); ++k)
        {
            scatter(cluster, k, lone, m[k]);
            keep[m[k]] = survive[k];
        }
    }
    lastStep_ = last;
    if (std::find(keep.begin(), keep.end(), 0) != keep.end())
    {
        std::size_t m = 0;
        for (std::size_t k = 0; k < keep.size(); ++k)
            if (keep[k]) apart.place[m++] = apart.place[k];
        apart.place.resize(m);
        lone.compact(keep);
    }
    // Back at the places they had, the foam proper's by id (its sub-steps
    // removed some, merged others and may have re-sorted it).
    const std::size_t nf = b_.size(), nl = lone.size();
    std::vector<std::int32_t> slot(apart.size, -1);
    for (std::size_t i = 0; i < nf; ++i) slot[apart.foamPlace.at(b_.id[i])] = std::int32_t(i);
    for (std::size_t k = 0; k < nl; ++k) slot[apart.place[k]] = std::int32_t(nf + k);
    std::vector<std::int32_t> order;
    order.reserve(nf + nl);
    for (const auto i : slot)
        if (i >= 0) order.push_back(i);
    const bool withNormals = wallNormals_.size() == nf;
    b_.reserve(nf + nl);
    for (std::size_t k = 0; k < nl; ++k)
    {
        b_.append(lone, k);
        if (withNormals) wallNormals_.emplace_back();
    }
    b_.permute(order);
    if (withNormals) applyOrder(wallNormals_, order);
    else wallNormals_.clear();
    // The last geometry's pairs follow their bubbles (its volumes do not);
    // one of another set of bubbles goes.
    bool current = true;
    for (const auto* pairs : {&topo_.contacts, &topo_.weakNeighbours, &topo_.approaching})
        for (const auto& [i, j] : *pairs) current &= std::size_t(std::max(i, j)) < nf;
    for (const auto h : topo_.hidden) current &= std::size_t(h) < nf;
    topo_.volumes.clear();
    topo_.filmAreas.clear();
    topo_.hasVolumes = topo_.hasFilms = false;
    if (!current) topo_.clear();
    else
    {
        std::vector<std::int32_t> to(order.size());
        for (std::size_t k = 0; k < order.size(); ++k) to[order[k]] = std::int32_t(k);
        topo_.renumber(to);
    }
    topoValid_ = false;
    s_ = BubbleSamples();
    exposed_.clear();
    apart = IntervalLone();
}

void BubbleFoam::advanceCluster(const LiquidField* liquid, const SolidField* solid, Scalar dt, Bubbles& cluster,
                                std::vector<std::uint8_t>& keep, StepStats& st)
{
    // A foam of its own, from this foam's clock and step count (the draws),
    // that splits no clusters of its own; the bubbles keep their places.
    BubbleFoam own(p_, makePowerDiagramGeometry(false));
    own.splitClusters_ = false;
    State s;
    s.bubbles = cluster;
    s.counters.injected = cluster.size();
    s.step = step_;
    s.nextId = *std::max_element(cluster.id.begin(), cluster.id.end()) + 1;
    s.time = time_ - dt;
    s.nextStep = p_.maxStep;
    s.lastStep = lastStep_;
    own.restore(s);
    const StepStats o = own.advance(liquid, solid, dt);
    ++st.clusters;
    st.clusterBubbles += cluster.size();
    st.clusterSteps += o.substeps;
    st.pcgIterations += o.pcgIterations;
    st.pcgConverged &= o.pcgConverged;
    st.contacts += o.contacts;
    st.weakNeighbours += o.weakNeighbours;
    st.hidden += o.hidden;
    st.geometries += o.geometries;
    st.maxVolumeError = std::max(st.maxVolumeError, o.maxVolumeError);
    st.meanVolumeError = std::max(st.meanVolumeError, o.meanVolumeError);
    // Its phases count as the foam's (not as the lone bubbles', whose timer
    // runs around this).
    PhaseTimes t = o.seconds;
    st.seconds.lone -= t.total;
    t.total = 0;
    st.seconds.add(t);
    // What burst or merged in it counts here; the others come back.
    counters_.burst += o.total.burst;
    counters_.merged += o.total.merged;
    const Bubbles& after = own.bubbles();
    std::unordered_map<BubbleId, std::size_t> at;
    for (std::size_t k = 0; k < after.size(); ++k) at.emplace(after.id[k], k);
    keep.assign(cluster.size(), 0);
    for (std::size_t k = 0; k < cluster.size(); ++k)
    {
        const auto it = at.find(cluster.id[k]);
        if (it == at.end()) continue;
        scatter(after, it->second, cluster, k);
        keep[k] = 1;
    }
}

} // namespace froth
