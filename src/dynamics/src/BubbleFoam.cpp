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
#include "froth/Random.h"
#include "froth/SpatialOrder.h"
#include "froth/VolumeCorrection.h"

namespace froth {

namespace {
constexpr Scalar pi = 3.14159265358979323846;
constexpr Scalar inf = std::numeric_limits<Scalar>::infinity();
typedef std::chrono::steady_clock Clock;
// The step controller aims at 0.9 of the step's limits, for a retry and for
// the next step.  The next step's prediction counts half of this step's
// velocity change: counting all of it (a bubble that keeps accelerating)
// took 15 sub-steps per 0.01 s in the 16K step benchmark, ignoring it
// retried now and then; the margins were chosen from five such runs
// (doc/method.md §5 describes the controller).
constexpr Scalar retryMargin = 0.9, growMargin = 0.9, growVelocityChange = 0.5;
// Bubbles are stored in a spatial order (froth/SpatialOrder.h), re-sorted
// every reorderInterval sub-steps: a foam moves less than a radius in that
// many, so the order decays slowly, and the sort (about 1 % of a sub-step at
// 1M bubbles) is paid once per interval.  Below reorderMinBubbles the state
// fits in the cache and the order is left as injected.
constexpr std::uint64_t reorderInterval = 32;
constexpr std::size_t reorderMinBubbles = 8192;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Stability limit of symplectic Euler on the linearised system
// M dv/dt = K x + C v (K = ∂f/∂x, C = ∂f/∂v).  A mode with
// omega^2 = -K/m and rate gamma = -C/m is stable while
// h^2 omega^2 + 2 h gamma < 4; omega^2 and gamma are bounded above by the
// Gershgorin row sums of M^-1/2 K M^-1/2 and M^-1/2 C M^-1/2 (Frobenius
// norms of the blocks), so the bound is conservative.  inf: no implicit
// term, any h is stable.
Scalar explicitStableStep(const ForceAccumulator& f, const Topology& t, const std::vector<Scalar>& m)
{
    const std::size_t n = m.size();
    std::vector<Scalar> lk(n), lc(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        lk[i] = f.dfdx[i].norm() / m[i];
        lc[i] = f.dfdv[i].norm() / m[i];
    }
    for (std::size_t e = 0; e < t.contacts.size(); ++e)
    {
        const auto [i, j] = t.contacts[e];
        const Scalar s = 1 / std::sqrt(m[i] * m[j]);
        const Scalar k = f.dfdxEdge[e].norm() * s, c = (std::abs(f.dfdvEdge[e]) + std::abs(f.dfdvEdgeNormal[e])) * std::sqrt(3.0) * s;
        lk[i] += k; lk[j] += k;
        lc[i] += c; lc[j] += c;
    }
    Scalar h = inf;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (lk[i] > 0) h = std::min(h, (-lc[i] + std::sqrt(lc[i] * lc[i] + 4 * lk[i])) / lk[i]);
        else if (lc[i] > 0) h = std::min(h, 2 / lc[i]);
    }
    return h;
}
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
    n.solid = p_.walls || p_.solidAdhesion > 0 || p_.solidAttraction > 0
           || (p_.burstRate > 0 && p_.wallBurstFactor != 1);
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
    return State{b_, counters_, step_, nextId_, time_, hNext_, lastStep_};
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
    wallNormals_.clear();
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
    const auto t0 = Clock::now();
    StepStats st;
    const Counters before = counters_;
    st.minSubstep = inf;
    Scalar left = dt;
    while (left > 1e-12 * dt)
    {
        Scalar h = std::min({left, p_.maxStep, hNext_});
        // Avoid a sliver at the end of the interval.
        if (left - h < 1e-3 * h) h = left;
        // Lone bubbles over this sub-step take their own steps
        // (froth/LoneBubbles.h); the foam proper sub-steps together.
        if (b_.size() >= reorderMinBubbles && step_ % reorderInterval == 0) reorder();
        Bubbles lone;
        if (p_.loneBubbles && p_.integrator == Integrator::implicitEuler && b_.size() > 1)
            splitLone(liquid, solid, h, lone, st);
        substep(liquid, solid, h, st);
        if (!lone.empty()) advanceLone(liquid, solid, lastH_, lone, st);
        foamPlace_.clear();
        lonePlace_.clear();
        left -= lastH_;
    }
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
    st.contacts = topo_.contacts.size();
    st.weakNeighbours = topo_.weakNeighbours.size();
    st.hidden = topo_.hidden.size();
    if (st.substeps == 0) st.minSubstep = 0;
    st.seconds.total = since(t0);
    return st;
}

void BubbleFoam::splitLone(const LiquidField* liquid, const SolidField* solid, Scalar dt, Bubbles& lone, StepStats& st)
{
    const auto t0 = Clock::now();
    const std::size_t n = b_.size();
    std::vector<Scalar> phi(n), wall;
    std::vector<Vec3> gradPhi(n), u;
    if (liquid)
    {
        if (p_.dragCoefficient > 0) u.resize(n);
        liquid->sample(n, b_.x.data(), b_.hint.data(), phi.data(), gradPhi.data(), u.empty() ? nullptr : u.data());
    }
    if (solid && needs().solid)
    {
        std::vector<Vec3> g(n);
        wall.resize(n);
        solid->sampleContainer(n, b_.x.data(), b_.hint.data(), wall.data(), g.data());
    }
    if (!liquid) phi.clear();
    std::vector<std::uint8_t> isLone = findLoneBubbles(b_, p_, phi, wall, u, dt);
    // The foam proper keeps its order (a subsequence of the foam's), so that
    // an unchanged split keeps the kept triangulation; the merge puts every
    // bubble back at its place, so that the foam's order (which the cloud
    // writes and a restart reads) does not depend on the split.
    if (std::none_of(isLone.begin(), isLone.end(), [](std::uint8_t c) { return c; })) return;
    topoValid_ = false;
    std::vector<std::uint8_t> keep(n);
    foamPlace_.clear();
    lonePlace_.clear();
    for (std::size_t i = 0; i < n; ++i)
    {
        keep[i] = !isLone[i];
        (keep[i] ? foamPlace_ : lonePlace_).push_back(std::int32_t(i));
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
    st.seconds.lone += since(t0);
}

void BubbleFoam::advanceLone(const LiquidField* liquid, const SolidField* solid, Scalar dt, Bubbles& lone, StepStats& st)
{
    const auto t0 = Clock::now();
    const LoneReport rep = advanceLoneBubbles(lone, p_, liquid, solid, dt);
    st.lone = std::max(st.lone, rep.bubbles);
    st.loneSteps += rep.steps;
    // Bursting over the whole advance (the hazard law does not depend on
    // how the interval is cut); nothing to coalesce with.  The draws have
    // a seed of their own, apart from the foam's per-step draws.
    std::vector<std::uint8_t> keep(lone.size(), 1);
    std::size_t burst = 0;
    if (p_.burstRate > 0)
        for (std::size_t i = 0; i < lone.size(); ++i)
        {
            if (lone.cls[i] == BubbleClass::liquid) continue;
            const Scalar P = burstProbability(p_, lone.r[i], lone.age[i] - dt, dt);
            if (uniform01(p_.seed ^ 0x4C6F6E65ull, lone.id[i], step_) < P) { keep[i] = 0; ++burst; }
        }
    counters_.burst += burst;
    // Merge back in the foam's order: both parts kept theirs, and the foam
    // proper's bubbles that burst or merged took their places with them.
    const Bubbles foam = std::move(b_);
    const std::vector<WallNormals> normals = std::move(wallNormals_);
    const bool withNormals = normals.size() == foam.size();
    b_ = Bubbles();
    b_.reserve(foam.size() + lone.size());
    wallNormals_.clear();
    std::vector<std::int32_t> foamTo(foam.size());
    auto put = [&](const Bubbles& from, std::size_t i) {
        b_.push(from.id[i], from.x[i], from.v[i], from.r[i], from.V0[i], from.hint[i]);
        b_.age.back() = from.age[i];
        b_.cls.back() = from.cls[i];
        b_.touchedSolid.back() = from.touchedSolid[i];
        b_.dv.back() = from.dv[i];
    };
    // (Places known for both parts, as they are unless a split went wrong;
    // else the lone bubbles go after the foam proper.)
    const bool ordered = foamPlace_.size() == foam.size() && lonePlace_.size() == lone.size();
    std::size_t f = 0, l = 0;
    while (f < foam.size() || l < lone.size())
    {
        const bool takeLone = f == foam.size() || (ordered && l < lone.size() && lonePlace_[l] < foamPlace_[f]);
        if (takeLone)
        {
            if (keep[l]) { put(lone, l); if (withNormals) wallNormals_.emplace_back(); }
            ++l;
        }
        else
        {
            foamTo[f] = std::int32_t(b_.size());
            put(foam, f);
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
    st.seconds.lone += since(t0);
}

void BubbleFoam::sampleCentres(const LiquidField* liquid, const SolidField* solid, StepStats&)
{
    const std::size_t n = b_.size();
    s_.hasLiquid = liquid != nullptr;
    s_.hasVelocity = liquid && p_.dragCoefficient > 0;
    s_.hasSolid = solid != nullptr && needs().solid;
    s_.phi.assign(n, inf);
    s_.gradPhi.assign(n, Vec3::Zero());
    s_.u.assign(s_.hasVelocity ? n : 0, Vec3::Zero());
    if (liquid && n)
        liquid->sample(n, b_.x.data(), b_.hint.data(), s_.phi.data(), s_.gradPhi.data(),
                       s_.hasVelocity ? s_.u.data() : nullptr);
    s_.psi.assign(n, inf);
    s_.gradPsi.assign(n, Vec3::Zero());
    s_.wall.assign(n, inf);
    s_.gradWall.assign(n, Vec3::Zero());
    if (s_.hasSolid && n)
    {
        const bool same = solid->containerIsSolid();
        solid->sampleContainer(n, b_.x.data(), b_.hint.data(), s_.wall.data(), s_.gradWall.data());
        // A centre outside the container (injected there, or moved by the
        // caller): project it in along the gradient, a few rounds for corners.
        if (p_.walls)
            for (int round = 0; round < 8; ++round)
            {
                std::vector<std::int32_t> bad;
                for (std::size_t i = 0; i < n; ++i)
                    if (!(s_.wall[i] >= 0)) bad.push_back(i);
                if (bad.empty()) break;
                std::vector<Vec3> x(bad.size());
                std::vector<Hint> hh(bad.size());
                std::vector<Scalar> ps(bad.size());
                std::vector<Vec3> gp(bad.size());
                for (std::size_t k = 0; k < bad.size(); ++k)
                {
                    const auto i = bad[k];
                    const Vec3 g = s_.gradWall[i].norm() > 0 ? s_.gradWall[i].normalized() : Vec3::UnitZ().eval();
                    b_.x[i] -= (s_.wall[i] - 1e-6 * b_.r[i]) * g;
                    const Scalar vn = b_.v[i].dot(g);
                    if (vn < 0) b_.v[i] -= vn * g;
                    x[k] = b_.x[i];
                    hh[k] = b_.hint[i];
                }
                solid->sampleContainer(bad.size(), x.data(), hh.data(), ps.data(), gp.data());
                for (std::size_t k = 0; k < bad.size(); ++k)
                {
                    s_.wall[bad[k]] = ps[k];
                    s_.gradWall[bad[k]] = gp[k];
                    b_.hint[bad[k]] = hh[k];
                }
                topoValid_ = false;
            }
        // The solids themselves (adhesion, attraction, touchedSolid).
        if (same)
        {
            s_.psi = s_.wall;
            s_.gradPsi = s_.gradWall;
        }
        else
            solid->sample(n, b_.x.data(), b_.hint.data(), s_.psi.data(), s_.gradPsi.data());
        for (std::size_t i = 0; i < n; ++i)
            if (s_.psi[i] < b_.r[i]) b_.touchedSolid[i] = 1;
    }
    s_.submerged.resize(n);
    for (std::size_t i = 0; i < n; ++i) s_.submerged[i] = submergedFraction(s_.phi[i], b_.r[i]);
}

void BubbleFoam::enforceWalls(const SolidField& solid, const std::vector<Vec3>& x0, StepStats&)
{
    // Conservative advancement (sphere tracing): from x0 move towards x1 by
    // psi, the radius of a solid-free ball, so that no centre crosses a
    // solid however fast it moves.  At a hit the rest of the displacement
    // slides along the wall and is projected back if it ends inside.
    const std::size_t n = b_.size();
    wallNormals_.resize(n);
    std::vector<std::int32_t> act;
    for (std::size_t i = 0; i < n; ++i)
        if (!((b_.x[i] - x0[i]).norm() < s_.wall[i])) act.push_back(i);
        else wallNormals_[i].clear();
    if (act.empty()) return;
    std::vector<Vec3> p(act.size()), target(act.size()), normal(act.size(), Vec3::Zero());
    std::vector<std::uint8_t> hit(act.size(), 0), done(act.size(), 0);
    for (std::size_t k = 0; k < act.size(); ++k) { p[k] = x0[act[k]]; target[k] = b_.x[act[k]]; }
    std::vector<std::int32_t> live(act.size());
    for (std::size_t k = 0; k < act.size(); ++k) live[k] = k;
    std::vector<Vec3> q;
    std::vector<Hint> hh;
    std::vector<Scalar> ps;
    std::vector<Vec3> gp;
    auto query = [&](const std::vector<std::int32_t>& L, const std::vector<Vec3>& pts) {
        q.resize(L.size()); hh.resize(L.size()); ps.resize(L.size()); gp.resize(L.size());
        for (std::size_t m = 0; m < L.size(); ++m) { q[m] = pts[L[m]]; hh[m] = b_.hint[act[L[m]]]; }
        solid.sampleContainer(L.size(), q.data(), hh.data(), ps.data(), gp.data());
    };
    for (int round = 0; round < 64 && !live.empty(); ++round)
    {
        query(live, p);
        std::vector<std::int32_t> next;
        for (std::size_t m = 0; m < live.size(); ++m)
        {
            const auto k = live[m];
            const Scalar r = b_.r[act[k]];
            const Vec3 d = target[k] - p[k];
            const Scalar len = d.norm();
            if (ps[m] >= len) { p[k] = target[k]; continue; }
            if (ps[m] <= 1e-3 * r)
            {
                hit[k] = 1;
                normal[k] = gp[m].normalized();
                if (normal[k].allFinite()) wallNormals_[act[k]].add(normal[k]);
                continue;
            }
            p[k] += d * (ps[m] / len);
            next.push_back(k);
        }
        live.swap(next);
    }
    // Slide the rest of the displacement along the wall, then project.
    std::vector<std::int32_t> slid;
    std::vector<Vec3> start(p);
    for (std::size_t k = 0; k < act.size(); ++k)
        if (hit[k] && normal[k].allFinite())
        {
            Vec3 d = target[k] - p[k];
            const Scalar dn = d.dot(normal[k]);
            if (dn < 0) d -= dn * normal[k];
            p[k] += d;
            slid.push_back(k);
        }
    for (int round = 0; round < 4 && !slid.empty(); ++round)
    {
        query(slid, p);
        std::vector<std::int32_t> next;
        for (std::size_t m = 0; m < slid.size(); ++m)
        {
            const auto k = slid[m];
            const Scalar delta = 1e-6 * b_.r[act[k]];
            if (ps[m] >= delta) continue;
            const Vec3 g = gp[m].normalized();
            if (!g.allFinite()) continue;
            p[k] -= (ps[m] - delta) * g;
            wallNormals_[act[k]].add(g);
            next.push_back(k);
        }
        slid.swap(next);
    }
    if (!slid.empty())
    {
        // Still not out after the projections: verify, else stay at the hit point.
        query(slid, p);
        for (std::size_t m = 0; m < slid.size(); ++m)
            if (!(ps[m] >= 0)) p[slid[m]] = start[slid[m]];
    }
    for (std::size_t k = 0; k < act.size(); ++k)
    {
        const auto i = act[k];
        b_.x[i] = p[k];
        // Inelastic walls: no velocity into any wall met.
        const WallNormals& w = wallNormals_[i];
        for (int m = 0; m < w.count; ++m)
        {
            const Scalar vn = b_.v[i].dot(w.n[m]);
            if (vn < 0) b_.v[i] -= vn * w.n[m];
        }
    }
}

void BubbleFoam::substep(const LiquidField* liquid, const SolidField* solid, Scalar h, StepStats& st)
{
    PhaseTimes& T = st.seconds;
    const std::size_t n = b_.size();
    lastH_ = h;
    if (n == 0)
    {
        time_ += h;
        ++step_;
        ++st.substeps;
        st.minSubstep = std::min(st.minSubstep, h);
        st.maxSubstep = std::max(st.maxSubstep, h);
        return;
    }
    auto t0 = Clock::now();
    sampleCentres(liquid, solid, st);
    T.sampling += since(t0);

    // One geometry per step, of the state the last step handed out (so that
    // a restart or a replica repeats the step): contacts for the forces, and
    // volumes and films for the volume correction after the move.
    t0 = Clock::now();
    const int passes = p_.volumeCorrection > 0 ? p_.volumePasses : 0;
    const bool withVolumes = passes > 0 || p_.measureVolumes;
    if (!topoValid_ || (withVolumes && !topo_.hasVolumes)) computeGeometry(withVolumes, st);
    topoValid_ = true;
    T.geometry += since(t0);
    if (withVolumes && !p_.measureVolumes)
    {
        const VolumeError e = volumeError(b_, topo_, solidFactors());
        st.maxVolumeError = std::max(st.maxVolumeError, e.max);
        st.meanVolumeError = std::max(st.meanVolumeError, e.mean);
    }
    std::vector<Vec3> xMeasured;
    if (passes > 0) xMeasured = b_.x;

    t0 = Clock::now();
    const FieldNeeds need = needs();
    adj_.build(n, topo_, true);
    if (liquid && need.sphereSamples)
        classify(b_, adj_, liquid, directions_, s_, b_.cls, exposed_,
                 p_.sphereSampling == SphereSampling::tangentPlane);
    else
    {
        // Centre rule only (no surface force configured: no sphere samples).
        exposed_.assign(n, 2);
        s_.surfaceWeight.assign(n, 0);
        for (std::size_t i = 0; i < n; ++i)
        {
            const Scalar ph = s_.phi[i];
            b_.cls[i] = ph < -b_.r[i] ? BubbleClass::liquid : ph <= b_.r[i] ? BubbleClass::surface : BubbleClass::air;
            if (b_.cls[i] == BubbleClass::surface) s_.surfaceWeight[i] = surfaceWindow(ph, b_.r[i]);
        }
    }
    T.classification += since(t0);

    t0 = Clock::now();
    // Neighbours whose gap this step would close: their film drains within
    // it (froth/Forces.h, film friction).
    topo_.approaching.clear();
    if (p_.filmDamping > 0 && p_.integrator == Integrator::implicitEuler)
        for (const auto& [i, j] : topo_.weakNeighbours)
        {
            const Vec3 d = b_.x[i] - b_.x[j];
            const Scalar len = d.norm(), gap = len - b_.r[i] - b_.r[j];
            if (!(gap > 0)) continue;
            const Scalar closing = -(b_.v[i] - b_.v[j]).dot(d) / len;
            if (h * closing > gap) topo_.approaching.push_back({i, j});
        }
    const ForceInput in{b_, topo_, s_, p_, b_.V0, h};
    computeForces(in, forces_);
    std::vector<Scalar> mass(n);
    for (std::size_t i = 0; i < n; ++i) mass[i] = inertialMass(p_, b_.V0[i], s_.submerged[i]);
    // How far the step may move the foam (froth/StepLimits.h): relative
    // motion of neighbours, crossings of the surface and the walls.
    limits_.build(b_, topo_, s_, p_.maxDisplacement);
    T.forces += since(t0);

    // Solve; shrink h while the solve fails (by half) or a bubble in contact
    // would move more than maxDisplacement radii (the contacts would be
    // stale; by the factor that predicts it fits, with a margin).
    // Warm start: the last step's velocity change, scaled to this step's
    // length (Δv is about proportional to h: 28 PCG iterations per sub-step
    // instead of 30 at 100K, and fewer retries), and down with the step on a
    // retry.  The last step's length is part of the saved state, so that a
    // restart reproduces the run.
    Vector guess(3 * n), dv;
    for (std::size_t i = 0; i < n; ++i) guess.segment<3>(3 * i) = b_.dv[i];
    if (lastStep_ > 0) guess *= h / lastStep_;
    const Scalar hFirst = h;
    const bool limited = !limits_.empty();
    auto withinReach = [&](Scalar h) { return !limited || limits_.fits(b_.v, dv, 1, h, 1); };
    // Factor of the retry after a step of size h that moved too far.
    auto shrink = [&](Scalar h) {
        return limits_.factor(b_.v, dv, 1, h, retryMargin, {0.9, 0.8, 0.7, 0.6, 0.5, 0.35, 0.25, 0.1});
    };
    // Bubbles whose centre rests on a wall and that are pushed into it: the
    // wall becomes a constraint of the solve (else the implicit coupling
    // would push their neighbours against a wall it does not know about).
    // Normals: the sampled grad psi and those the last wall pass met (a
    // corner has several).
    std::vector<Mat3>& wallP = wallP_;
    wallP.clear();
    if (s_.hasSolid && p_.walls)
    {
        wallP.assign(n, Mat3::Zero());
        wallNormals_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            if (!(s_.wall[i] <= 2e-3 * b_.r[i]))
            {
                wallNormals_[i].clear();
                continue;
            }
            if (s_.gradWall[i].squaredNorm() > 0) wallNormals_[i].add(s_.gradWall[i].normalized());
            for (int k = 0; k < wallNormals_[i].count; ++k)
            {
                const Vec3& nn = wallNormals_[i].n[k];
                if (forces_.f[i].dot(nn) < 0 || b_.v[i].dot(nn) < 0) wallP[i] += nn * nn.transpose();
            }
        }
    }
    SolveReport rep;
    int retries = 0;
    if (p_.integrator == Integrator::symplecticEuler)
    {
        // Explicit in v, then x with the new v: no solve, but the step is
        // capped at the stability limit of the stiffest bubble (the
        // Jacobians the implicit step would use tell it).
        t0 = Clock::now();
        const Scalar hs = p_.explicitSafety * explicitStableStep(forces_, topo_, mass);
        if (hs < p_.minStep)
        {
            std::ostringstream s;
            s << "integrator symplecticEuler: the stable step " << hs << " s is below minStep = " << p_.minStep
              << " s (stiffness or damping too high for an explicit step); use implicitEuler";
            throw std::runtime_error(s.str());
        }
        h = std::min(h, hs);
        dv.resize(3 * n);
        for (;;)
        {
            for (std::size_t i = 0; i < n; ++i)
            {
                Vec3 d = (h / mass[i]) * forces_.f[i];
                // Walls as in the implicit filter: no velocity into them.
                if (!wallP.empty()) d = d - wallP[i] * d - wallP[i] * b_.v[i];
                dv.segment<3>(3 * i) = d;
            }
            if (withinReach(h)) break;
            const Scalar f = shrink(h);
            if (h * f < p_.minStep) break;
            h *= f;
            ++st.retries;
            ++retries;
        }
        rep.converged = true;
        T.solve += since(t0);
    }
    else
    {
        for (;;)
        {
            t0 = Clock::now();
            system_.assemble(b_, topo_, forces_, mass, h);
            if (!wallP.empty()) system_.constrain(b_, wallP, mass);
            T.assembly += since(t0);
            t0 = Clock::now();
            rep = system_.solve(p_, guess * (h / hFirst), dv);
            T.solve += since(t0);
            st.pcgIterations += rep.iterations;
            st.pcgMaxIterations = std::max(st.pcgMaxIterations, rep.iterations);
            st.preconditionerFailed |= rep.preconditionerFailed;
            if (rep.converged && withinReach(h)) break;
            const Scalar f = rep.converged ? shrink(h) : 0.5;
            if (h * f < p_.minStep) break;
            h *= f;
            ++st.retries;
            ++retries;
        }
    }
    st.pcgConverged &= rep.converged;
    lastH_ = h;
    lastStep_ = h;

    // Velocities and positions (both integrators: x moves with the new v).
    std::vector<Vec3> x0;
    if (s_.hasSolid && p_.walls) x0 = b_.x;
    for (std::size_t i = 0; i < n; ++i)
    {
        Vec3 d = dv.segment<3>(3 * i);
        if (!d.allFinite()) { d.setZero(); dv.segment<3>(3 * i).setZero(); } // a failed solve at minStep: keep v
        b_.dv[i] = d;
        b_.v[i] += d;
        b_.x[i] += h * b_.v[i];
    }
    // The next step: as large as the prediction from the new velocities and
    // this step's change allows (at most doubled), never larger after a retry.
    Scalar grow = 2;
    if (limited)
        grow = limits_.factor(b_.v, dv, growVelocityChange, h, growMargin, {2.0, 1.6, 1.3, 1.15, 1.0, 0.9, 0.8, 0.7, 0.6, 0.5},
                              true);
    if (retries) grow = std::min<Scalar>(grow, 1);
    if (s_.hasSolid && p_.walls)
    {
        t0 = Clock::now();
        enforceWalls(*solid, x0, st);
        T.walls += since(t0);
    }
    for (std::size_t i = 0; i < n; ++i)
        if (b_.cls[i] != BubbleClass::liquid) b_.age[i] += h;
    topoValid_ = false;
    if (passes > 0) correctVolumePasses(xMeasured, h, passes, st);

    if (p_.measureVolumes)
    {
        // The state handed out, measured; the next step reuses this geometry.
        t0 = Clock::now();
        computeGeometry(true, st);
        topoValid_ = true;
        T.geometry += since(t0);
        const VolumeError e = volumeError(b_, topo_, solidFactors());
        st.maxVolumeError = std::max(st.maxVolumeError, e.max);
        st.meanVolumeError = std::max(st.meanVolumeError, e.mean);
    }

    t0 = Clock::now();
    topologyChanges(h, st);
    T.topology += since(t0);

    time_ += h;
    ++step_;
    ++st.substeps;
    st.minSubstep = std::min(st.minSubstep, h);
    st.maxSubstep = std::max(st.maxSubstep, h);
    hNext_ = std::max(p_.minStep, std::min(p_.maxStep, grow * h));
}

std::vector<Scalar> BubbleFoam::solidFactors() const
{
    std::vector<Scalar> factor(b_.size(), 1.0);
    if (p_.solidVolumeFactor != 1 && s_.hasSolid)
        for (std::size_t i = 0; i < b_.size(); ++i)
            if (s_.psi[i] < b_.r[i]) factor[i] = p_.solidVolumeFactor;
    return factor;
}

void BubbleFoam::correctVolumePasses(const std::vector<Vec3>& xMeasured, Scalar h, int passes, StepStats& st)
{
    PhaseTimes& T = st.seconds;
    const std::vector<Scalar> factor = solidFactors();
    for (int k = 0; k < passes; ++k)
    {
        // The first pass corrects the moved foam with the geometry measured
        // before the move, its volumes carried along the move to first order;
        // a further pass measures the moved foam.
        if (k > 0)
        {
            const auto tg = Clock::now();
            computeGeometry(true, st);
            T.geometry += since(tg);
        }
        const auto t0 = Clock::now();
        const std::vector<Vec3>& at = k == 0 ? xMeasured : b_.x;
        const std::vector<Scalar> V = k == 0 ? movedVolumes(b_, topo_, at) : topo_.volumes;
        if (k == 0) st.maxVolumeErrorBeforeCorrection = std::max(st.maxVolumeErrorBeforeCorrection, volumeError(b_, V, factor).max);
        if (p_.volumeMethod == VolumeMethod::newton) correctVolumesNewton(b_, topo_, at, V, factor, p_.volumeCorrection * h);
        else correctVolumes(b_, V, factor, p_.volumeCorrection * h);
        T.volume += since(t0);
    }
    topoValid_ = false; // radii changed
}

void BubbleFoam::reorder()
{
    const std::vector<std::int32_t> order = spatialOrder(b_.x);
    if (isIdentity(order)) return;
    b_.permute(order);
    if (wallNormals_.size() == order.size()) applyOrder(wallNormals_, order);
    // The geometry of the last sub-step stays valid under new indices.
    if (topoValid_)
    {
        std::vector<std::int32_t> to(order.size());
        for (std::size_t k = 0; k < order.size(); ++k) to[order[k]] = std::int32_t(k);
        topo_.renumber(to);
    }
}

void BubbleFoam::computeGeometry(bool withVolumes, StepStats& st)
{
    const bool films = withVolumes && p_.volumeCorrection > 0; // the Jacobian and the move's prediction
    geometry_->compute(b_, withVolumes, films, topo_);
    ++st.geometries;
    st.triangulationsKept += topo_.keptTriangulation;
    st.triangulationRepairs += topo_.repairs;
}

void BubbleFoam::topologyChanges(Scalar h, StepStats&)
{
    if (!(p_.burstRate > 0)) return;
    const std::size_t n = b_.size();
    // Draws keyed by (seed, id, step): independent of order and restarts.
    std::vector<std::int32_t> chosen;
    const bool wallFactor = p_.wallBurstFactor != 1 && s_.hasSolid && s_.psi.size() == n;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (b_.cls[i] == BubbleClass::liquid) continue;
        // psi of the step's start (the walls kept the centre on the fluid side).
        const Scalar f = wallFactor ? burstFactor(p_, b_.r[i], s_.psi[i]) : 1;
        const Scalar P = burstProbability(p_, b_.r[i], b_.age[i] - h, h, f);
        if (uniform01(p_.seed, b_.id[i], step_) < P) chosen.push_back(i);
    }
    if (chosen.empty()) return;
    // The adjacency of the latest geometry (indices unchanged so far).
    if (topoValid_) adj_.build(n, topo_, true);
    std::vector<std::uint8_t> keep(n, 1);
    std::vector<std::int32_t> into(n, -1); // merge destination of a removed bubble
    auto find = [&](std::int32_t j) { while (into[j] >= 0) j = into[j]; return j; };
    for (const auto i : chosen)
    {
        std::int32_t target = -1;
        if (p_.coalesce && !exposedToAir(b_, adj_, s_, directions_, exposed_, i))
        {
            // Inside the foam: coalesce with the closest neighbour.
            Scalar best = inf;
            for (auto k = adj_.offset[i]; k < adj_.offset[i + 1]; ++k)
            {
                const auto j = find(adj_.index[k]);
                if (j == i || !keep[j]) continue;
                const Scalar d = (b_.x[j] - b_.x[i]).squaredNorm();
                if (d < best) { best = d; target = j; }
            }
        }
        keep[i] = 0;
        if (target < 0) { ++counters_.burst; continue; }
        const std::int32_t j = target;
        const Scalar Vi = b_.V0[i], Vj = b_.V0[j], V = Vi + Vj;
        b_.x[j] = (Vj * b_.x[j] + Vi * b_.x[i]) / V;
        b_.v[j] = (Vj * b_.v[j] + Vi * b_.v[i]) / V;
        b_.dv[j] = (Vj * b_.dv[j] + Vi * b_.dv[i]) / V;
        b_.r[j] *= std::cbrt(V / Vj);
        b_.V0[j] = V;
        b_.touchedSolid[j] |= b_.touchedSolid[i];
        into[i] = j;
        ++counters_.merged;
    }
    if (std::any_of(into.begin(), into.end(), [](std::int32_t k) { return k >= 0; }))
        topoValid_ = false; // a survivor grew and moved: rebuild
    removeIndices(keep);
}

} // namespace froth
