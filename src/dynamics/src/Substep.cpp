// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// One sub-step of the foam (method.md §5–§7), in the phases that PhaseTimes
// times: sampling, geometry, classification, forces, assembly and solve,
// the move, walls, volume correction, topology changes.
#include "froth/BubbleFoam.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "froth/Bursting.h"
#include "froth/Classification.h"
#include "froth/InducedFlow.h"
#include "froth/Random.h"
#include "froth/VolumeCorrection.h"
#include "PhaseTimer.h"

namespace froth {

namespace {
constexpr Scalar inf = std::numeric_limits<Scalar>::infinity();
// The step controller aims at 0.9 of the step's limits, for a retry and for
// the next step.  The next step's prediction counts half of this step's
// velocity change: counting all of it (a bubble that keeps accelerating)
// took many more sub-steps in the 16K step benchmark, ignoring it retried
// now and then; the margins were chosen from five such runs (method.md §5
// describes the controller).
constexpr Scalar retryMargin = 0.9, growMargin = 0.9, growVelocityChange = 0.5;
// A centre within wallContact radii of a wall rests on it: the solve holds
// it there as a constraint, and the wall pass slides it along the wall
// (one threshold for both: a centre between two thresholds was held by the
// solve but sphere-traced along the wall by steps of its tiny psi, and a
// bubble sliding up a glass crawled at a tenth of its velocity).
constexpr Scalar wallContact = 2e-3;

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

void BubbleFoam::sampleCentres(const LiquidField* liquid, const SolidField* solid, StepStats&)
{
    const std::size_t n = b_.size();
    s_.hasLiquid = liquid != nullptr;
    s_.hasVelocity = liquid && p_.dragCoefficient > 0;
    s_.hasSolid = solid != nullptr && needs().solid;
    s_.phi.assign(n, inf);
    s_.gradPhi.assign(n, Vec3::Zero());
    s_.u.assign(s_.hasVelocity ? n : 0, Vec3::Zero());
    // The lone bubbles' split may have sampled these centres already.
    const CentreSamples& c = centres_;
    const bool split = c.x.size() == n && c.x == b_.x;
    const bool splitLiquid = split && c.liquid == (liquid != nullptr) && (!s_.hasVelocity || c.u.size() == n);
    if (liquid && n && splitLiquid)
    {
        s_.phi = c.phi;
        s_.gradPhi = c.gradPhi;
        if (s_.hasVelocity) s_.u = c.u;
        flow_.clear();
        if (s_.hasVelocity && c.flow.size() == n) flow_ = c.flow;
    }
    else if (liquid && n)
    {
        liquid->sample(n, b_.x.data(), b_.hint.data(), s_.phi.data(), s_.gradPhi.data(),
                       s_.hasVelocity ? s_.u.data() : nullptr);
        flow_.clear();
        if (s_.hasVelocity && p_.inducedFlow > 0) inducedFlow(b_, s_.phi, s_.u, p_.inducedFlow, flow_);
    }
    else flow_.clear();
    // A fast region's own foam: the flow that the whole foam induced at the
    // step's start (its bubbles are a part of those that induce it).
    if (givenFlow_.size() == n && flow_.empty()) flow_ = givenFlow_;
    if (s_.hasVelocity && flow_.size() == n)
        for (std::size_t i = 0; i < n; ++i) s_.u[i] += flow_[i];
    s_.psi.assign(n, inf);
    s_.gradPsi.assign(n, Vec3::Zero());
    s_.wall.assign(n, inf);
    s_.gradWall.assign(n, Vec3::Zero());
    if (s_.hasSolid && n)
    {
        const bool same = solid->containerIsSolid();
        if (split && c.solid && c.wall.size() == n)
        {
            s_.wall = c.wall;
            s_.gradWall = c.gradWall;
        }
        else solid->sampleContainer(n, b_.x.data(), b_.hint.data(), s_.wall.data(), s_.gradWall.data());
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
            if (ps[m] <= wallContact * r)
            {
                hit[k] = 1;
                normal[k] = gp[m].normalized();
                if (normal[k].allFinite()) wallNormals_[act[k]].add(normal[k]);
                continue;
            }
            p[k] += d * (ps[m] / len);
            normal[k] = gp[m].normalized();
            next.push_back(k);
        }
        live.swap(next);
    }
    // A centre moving along a wall just off it (psi above the contact's
    // threshold) advances by its tiny psi a round: where the rounds run out,
    // the wall met is the last one sampled, and the rest slides along it (a
    // bubble sliding up a glass would crawl at a few psi per step).
    for (const auto k : live)
        if (normal[k].allFinite() && normal[k].squaredNorm() > 0)
        {
            hit[k] = 1;
            wallNormals_[act[k]].add(normal[k]);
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
Scalar BubbleFoam::substep(const LiquidField* liquid, const SolidField* solid, Scalar h, StepStats& st)
{
    PhaseTimes& T = st.seconds;
    if (b_.size() == 0)
    {
        // Nothing to limit the next step: its suggestion stays.
        finishSubstep(h, hNext_, st);
        return h;
    }
    const int passes = p_.volumeCorrection > 0 ? p_.volumePasses : 0;
    {
        PhaseTimer timer(T.sampling);
        sampleCentres(liquid, solid, st);
    }
    measureGeometry(passes > 0 || p_.measureVolumes, st);
    if (measuredPassesDue_ && passes > 1)
    {
        // The last sub-step's passes on the foam it moved, measured now,
        // after the lone bubbles' split: this step's own geometry serves
        // them, and then the step, carried across them.
        // (measureVolumes: the state after them measured instead.)
        correctMeasuredVolumes(lastStep_, passes - 1, !p_.measureVolumes, st);
        if (p_.measureVolumes) measureState(st);
        else if (!topoValid_) measureGeometry(true, st);
        // The radii changed a little: the submerged shares follow them.
        for (std::size_t i = 0; i < b_.size(); ++i) s_.submerged[i] = submergedFraction(s_.phi[i], b_.r[i]);
    }
    measuredPassesDue_ = false;
    const std::vector<Vec3> xMeasured = passes > 0 ? b_.x : std::vector<Vec3>();
    classifyBubbles(liquid, st);
    accumulateForces(h, st);
    constrainWalls();
    Vector dv;
    int retries = 0;
    h = solveVelocities(h, dv, retries, st);
    std::vector<Vec3> x0, v0;
    if (!fast_.empty()) { x0 = b_.x; v0 = b_.v; }
    const Scalar grow = moveBubbles(h, dv, retries);
    if (s_.hasSolid && p_.walls)
    {
        PhaseTimer timer(T.walls);
        enforceWalls(*solid, xMoved_, st);
    }
    if (!fast_.empty())
    {
        PhaseTimer timer(T.fast);
        advanceFast(liquid, solid, h, x0, v0, st);
    }
    for (std::size_t i = 0; i < b_.size(); ++i)
        if (b_.cls[i] != BubbleClass::liquid) b_.age[i] += h;
    topoValid_ = false;
    // The volume correction (method.md §6): a pass on the moved foam with
    // the geometry measured before the move, then the passes that measure
    // the moved foam.  Those wait for the next sub-step's geometry, or at
    // the interval's end for everything else the interval does
    // (finishVolumes), so that the state handed out has had them.
    if (passes > 0) correctMovedVolumes(xMeasured, h, st);
    if (passes > 1) measuredPassesDue_ = true;
    else if (p_.measureVolumes) measureState(st);
    {
        PhaseTimer timer(T.topology);
        topologyChanges(h, st);
    }
    finishSubstep(h, grow * h, st);
    return h;
}

void BubbleFoam::finishSubstep(Scalar h, Scalar next, StepStats& st)
{
    time_ += h;
    ++step_;
    ++st.substeps;
    hNext_ = std::max(p_.minStep, std::min(p_.maxStep, next));
}

void BubbleFoam::measureGeometry(bool withVolumes, StepStats& st)
{
    // One geometry per step, of the state the last step handed out (so that
    // a restart or a replica repeats the step): volumes and films for the
    // volume correction, contacts for the forces.
    {
        PhaseTimer timer(st.seconds.geometry);
        if (!topoValid_ || (withVolumes && !topo_.hasVolumes)) computeGeometry(withVolumes, st);
        topoValid_ = true;
    }
    if (withVolumes && !p_.measureVolumes)
    {
        const VolumeError e = volumeError(b_, topo_, solidFactors());
        st.maxVolumeError = std::max(st.maxVolumeError, e.max);
        st.meanVolumeError = std::max(st.meanVolumeError, e.mean);
    }
}

void BubbleFoam::measureState(StepStats& st)
{
    // The state after the volume correction's last pass, measured; the step
    // after reuses this geometry.
    {
        PhaseTimer timer(st.seconds.geometry);
        computeGeometry(true, st);
        topoValid_ = true;
    }
    const VolumeError e = volumeError(b_, topo_, solidFactors());
    st.maxVolumeError = std::max(st.maxVolumeError, e.max);
    st.meanVolumeError = std::max(st.meanVolumeError, e.mean);
}

void BubbleFoam::classifyBubbles(const LiquidField* liquid, StepStats& st)
{
    PhaseTimer timer(st.seconds.classification);
    const std::size_t n = b_.size();
    adj_.build(n, topo_, true);
    if (liquid && needs().sphereSamples)
    {
        classify(b_, adj_, liquid, directions_, s_, b_.cls, exposed_,
                 p_.sphereSampling == SphereSampling::tangentPlane);
        return;
    }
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

void BubbleFoam::accumulateForces(Scalar h, StepStats& st)
{
    PhaseTimer timer(st.seconds.forces);
    const std::size_t n = b_.size();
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
    mass_.resize(n);
    for (std::size_t i = 0; i < n; ++i) mass_[i] = inertialMass(p_, b_.V0[i], s_.submerged[i]);
    // How far the step may move the foam (froth/StepLimits.h): relative
    // motion of neighbours, crossings of the surface and the walls.
    limits_.build(b_, topo_, s_, p_.maxDisplacement, pinned_.size() == n ? pinned_ : std::vector<std::uint8_t>());
}

void BubbleFoam::constrainWalls()
{
    // Bubbles whose centre rests on a wall and that are pushed into it: the
    // wall becomes a constraint of the solve (else the implicit coupling
    // would push their neighbours against a wall it does not know about).
    // Normals: the sampled grad psi and those the last wall pass met (a
    // corner has several).
    const std::size_t n = b_.size();
    wallP_.clear();
    if (s_.hasSolid && p_.walls)
    {
        wallP_.assign(n, Mat3::Zero());
        wallNormals_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            if (!(s_.wall[i] <= wallContact * b_.r[i]))
            {
                wallNormals_[i].clear();
                continue;
            }
            if (s_.gradWall[i].squaredNorm() > 0) wallNormals_[i].add(s_.gradWall[i].normalized());
            for (int k = 0; k < wallNormals_[i].count; ++k)
            {
                const Vec3& nn = wallNormals_[i].n[k];
                if (forces_.f[i].dot(nn) < 0 || b_.v[i].dot(nn) < 0) wallP_[i] += nn * nn.transpose();
            }
        }
    }
    // Bubbles whose motion is given (a fast region's neighbours) are held to
    // it in every direction.
    if (pinned_.size() == n)
    {
        if (wallP_.empty()) wallP_.assign(n, Mat3::Zero());
        for (std::size_t i = 0; i < n; ++i)
            if (pinned_[i]) wallP_[i] = Mat3::Identity();
    }
}

Scalar BubbleFoam::solveVelocities(Scalar h, Vector& dv, int& retries, StepStats& st)
{
    // Solve; shrink h while the solve fails (by half) or a bubble in contact
    // would move more than maxDisplacement radii (the contacts would be
    // stale; by the factor that predicts it fits, with a margin).
    // Warm start: the last step's velocity change, scaled to this step's
    // length (Δv is about proportional to h: fewer PCG iterations and
    // retries), and down with the step on a retry.  The last step's length
    // is part of the saved state, so that a restart reproduces the run.
    PhaseTimes& T = st.seconds;
    const std::size_t n = b_.size();
    Vector guess(3 * n);
    for (std::size_t i = 0; i < n; ++i) guess.segment<3>(3 * i) = b_.dv[i];
    if (lastStep_ > 0) guess *= h / lastStep_;
    const Scalar hFirst = h;
    // Within reach: every limit holds, or those it breaks make a fast region
    // that takes shorter steps of its own (multirate); none after a solve
    // that failed at minStep.
    fast_.clear();
    auto withinReach = [&](Scalar h) {
        fast_.clear();
        return limits_.empty() || limits_.fits(b_.v, dv, 1, h, 1) || fastRegion(h, dv);
    };
    // Factor of the retry after a step of size h that moved too far: one
    // that leaves at most a fast region's share of the bubbles outside.
    auto shrink = [&](Scalar h) {
        return limits_.factorAllowing(b_.v, dv, 1, h, retryMargin, {0.9, 0.8, 0.7, 0.6, 0.5, 0.35, 0.25, 0.1}, false,
                                      maxFastBubbles());
    };
    SolveReport rep;
    if (p_.integrator == Integrator::symplecticEuler)
    {
        // Explicit in v, then x with the new v: no solve, but the step is
        // capped at the stability limit of the stiffest bubble (the
        // Jacobians the implicit step would use tell it).
        PhaseTimer timer(T.solve);
        const Scalar hs = p_.explicitSafety * explicitStableStep(forces_, topo_, mass_);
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
                Vec3 d = (h / mass_[i]) * forces_.f[i];
                // Walls as in the implicit filter: no velocity into them.
                if (!wallP_.empty()) d = d - wallP_[i] * d - wallP_[i] * b_.v[i];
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
    }
    else
        for (;;)
        {
            {
                PhaseTimer timer(T.assembly);
                system_.assemble(b_, topo_, forces_, mass_, h);
                if (!wallP_.empty())
                {
                    // The given velocities of a fast region's neighbours; no
                    // velocity into the walls.
                    std::vector<Vec3> target;
                    if (pinned_.size() == n)
                    {
                        target.assign(n, Vec3::Zero());
                        for (std::size_t i = 0; i < n; ++i)
                            if (pinned_[i]) target[i] = pinnedVelocity_[i];
                    }
                    system_.constrain(b_, wallP_, mass_, target.empty() ? nullptr : &target);
                }
            }
            {
                PhaseTimer timer(T.solve);
                rep = system_.solve(p_, guess * (h / hFirst), dv);
            }
            st.pcgIterations += rep.iterations;
            st.pcgMaxIterations = std::max(st.pcgMaxIterations, rep.iterations);
            if (rep.converged && withinReach(h)) break;
            const Scalar f = rep.converged ? shrink(h) : 0.5;
            if (h * f < p_.minStep) break;
            h *= f;
            ++st.retries;
            ++retries;
        }
    st.pcgConverged &= rep.converged;
    lastStep_ = h;
    return h;
}

Scalar BubbleFoam::moveBubbles(Scalar h, Vector& dv, int retries)
{
    // Velocities and positions (both integrators: x moves with the new v).
    const std::size_t n = b_.size();
    xMoved_.clear();
    if (s_.hasSolid && p_.walls) xMoved_ = b_.x;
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
    // It grows from the step the controller wanted, not from this one where
    // the end of the interval cut it short: else every interval would start
    // again from that cut step and take sub-steps to grow back.
    const Scalar base = retries ? h : std::max(h, hNext_);
    Scalar grow = 2;
    if (!limits_.empty())
        grow = limits_.factorAllowing(b_.v, dv, growVelocityChange * base / h, base, growMargin,
                                      {2.0, 1.6, 1.3, 1.15, 1.0, 0.9, 0.8, 0.7, 0.6, 0.5}, true, maxFastBubbles());
    if (retries) grow = std::min<Scalar>(grow, 1);
    grow *= base / h;
    return grow;
}

std::vector<Scalar> BubbleFoam::solidFactors() const
{
    std::vector<Scalar> factor(b_.size(), 1.0);
    if (p_.solidVolumeFactor != 1 && s_.hasSolid)
        for (std::size_t i = 0; i < b_.size(); ++i)
            if (s_.psi[i] < b_.r[i]) factor[i] = p_.solidVolumeFactor;
    return factor;
}

void BubbleFoam::correctMovedVolumes(const std::vector<Vec3>& xMeasured, Scalar h, StepStats& st)
{
    // The moved foam, with the geometry measured before the move, its
    // volumes carried along the move to first order.
    PhaseTimer timer(st.seconds.volume);
    const std::vector<Scalar> factor = solidFactors();
    const std::vector<Scalar> V = movedVolumes(b_, topo_, xMeasured);
    st.maxVolumeErrorBeforeCorrection = std::max(st.maxVolumeErrorBeforeCorrection, volumeError(b_, V, factor).max);
    const Scalar gh = std::min(p_.volumeCorrection * h, p_.volumePassShare);
    if (p_.volumeMethod == VolumeMethod::newton) correctVolumesNewton(b_, topo_, xMeasured, V, factor, gh, p_.volumeDamping);
    else correctVolumes(b_, V, factor, gh);
    topoValid_ = false;
    measuredRadii_.clear();
}

void BubbleFoam::finishVolumes(const SolidField* solid, bool carry, StepStats& st)
{
    // The last sub-step's measured passes, once its lone bubbles are back
    // and its bubbles burst (and the interval's apart ones, when few): their
    // geometry, carried, serves the next interval's first sub-step.  The
    // merges dropped the samples; the solid factors need the solids'
    // distances.
    if (!measuredPassesDue_) return;
    measuredPassesDue_ = false;
    const std::size_t n = b_.size();
    if (p_.solidVolumeFactor != 1 && solid && needs().solid && s_.psi.size() != n)
    {
        s_.hasSolid = true;
        s_.psi.assign(n, 0);
        s_.gradPsi.assign(n, Vec3::Zero());
        if (n) solid->sample(n, b_.x.data(), b_.hint.data(), s_.psi.data(), s_.gradPsi.data());
    }
    correctMeasuredVolumes(lastStep_, p_.volumePasses - 1, carry && !p_.measureVolumes, st);
    if (p_.measureVolumes) measureState(st);
}

void BubbleFoam::correctMeasuredVolumes(Scalar h, int passes, bool carry, StepStats& st)
{
    // Each pass on a geometry of the foam as it is (the current one if it
    // is valid).  carry: the last one's geometry serves the sub-step, its
    // volumes carried across the pass's change of the radii (second order
    // in a change of a fraction of the volume error), so that a sub-step
    // with two passes measures one geometry.
    PhaseTimes& T = st.seconds;
    const std::vector<Scalar> factor = solidFactors();
    const Scalar gh = std::min(p_.volumeCorrection * h, p_.volumePassShare);
    std::vector<Scalar> rMeasured;
    VolumeJacobian measured;
    for (int k = 0; k < passes; ++k)
    {
        if (!topoValid_ || !topo_.hasFilms)
        {
            PhaseTimer timer(T.geometry);
            computeGeometry(true, st);
        }
        PhaseTimer timer(T.volume);
        const bool last = carry && k == passes - 1 && topo_.hasFilms;
        if (last)
        {
            rMeasured = b_.r;
            measured = volumeJacobian(b_.r, topo_, b_.x);
        }
        if (p_.volumeMethod == VolumeMethod::newton)
        {
            if (last) correctVolumesNewton(b_, topo_, measured, topo_.volumes, factor, gh, p_.volumeDamping);
            else correctVolumesNewton(b_, topo_, b_.x, topo_.volumes, factor, gh, p_.volumeDamping);
        }
        else correctVolumes(b_, topo_.volumes, factor, gh);
        topoValid_ = false;
    }
    if (!rMeasured.empty()) carryGeometry(std::move(rMeasured), measured);
}

void BubbleFoam::carryGeometry(std::vector<Scalar> rMeasured, const VolumeJacobian& measured)
{
    // topo_ was measured at rMeasured (its Jacobian there: measured): its
    // volumes follow the radii as they are now.  Its hidden bubbles stay
    // hidden until the next geometry (no film, no volume to carry): the
    // pass on the moved foam grows them by its bound again, whether or not
    // the last one's growth opened their cells, and the next measured pass
    // corrects what shows.
    const bool carried = topo_.hasFilms;
    if (carried) carryVolumes(b_, rMeasured, measured, topo_);
    topoValid_ = carried;
    measuredRadii_ = carried ? std::move(rMeasured) : std::vector<Scalar>();
}

void BubbleFoam::remeasure(const std::vector<Scalar>& measuredRadii)
{
    // The geometry a carried state's last pass measured, measured again:
    // a restored foam takes the same next step as the one that carried it.
    StepStats st;
    const std::vector<Scalar> r = b_.r;
    b_.r = measuredRadii;
    computeGeometry(true, st);
    const VolumeJacobian measured = volumeJacobian(b_.r, topo_, b_.x);
    b_.r = r;
    carryGeometry(measuredRadii, measured);
}

void BubbleFoam::computeGeometry(bool withVolumes, StepStats& st)
{
    const bool films = withVolumes && p_.volumeCorrection > 0; // the Jacobian and the move's prediction
    geometry_->compute(b_, withVolumes, films, topo_);
    measuredRadii_.clear();
    ++st.geometries;
    st.triangulationsKept += topo_.keptTriangulation;
    st.triangulationRepairs += topo_.repairs;
}

void BubbleFoam::topologyChanges(Scalar h, StepStats&)
{
    if (!(p_.burstRate > 0) && !(p_.hangingTime > 0)) return;
    const std::size_t n = b_.size();
    // Draws keyed by (seed, id, step): independent of order and restarts.
    std::vector<std::int32_t> chosen;
    const bool wallFactor = p_.wallBurstFactor != 1 && s_.hasSolid && s_.psi.size() == n;
    // Hanging bubbles burst (froth/Bursting.h), on draws of their own;
    // pops: those that do, and do not coalesce.
    std::vector<std::uint8_t> pops(n, 0);
    if (p_.hangingTime > 0)
    {
        const std::vector<std::uint8_t> hanging = hangingBubbles(b_, topo_, s_, p_);
        const Scalar P = hangingProbability(p_, h);
        for (std::size_t i = 0; i < n; ++i)
            pops[i] = hanging[i] && uniform01(p_.seed ^ 0x48616E67ull, b_.id[i], step_) < P;
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        if (pops[i]) { chosen.push_back(i); continue; }
        if (b_.cls[i] == BubbleClass::liquid || !(p_.burstRate > 0)) continue;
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
        if (p_.coalesce && !pops[i] && !exposedToAir(b_, adj_, s_, directions_, exposed_, i))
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

