// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
#include "PaperScenes.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "froth/InducedFlow.h"
#include "froth/Random.h"

namespace froth {

namespace {

constexpr Scalar frameLength = 1.0 / 30;

Scalar percentile(std::vector<Scalar> v, Scalar q)
{
    if (v.empty()) return 0;
    const std::size_t k = std::min(v.size() - 1, std::size_t(q * (v.size() - 1) + 0.5));
    std::nth_element(v.begin(), v.begin() + k, v.end());
    return v[k];
}

} // namespace

PaperScene paperScene(const std::string& name)
{
    // Diameters from the paper's text: soap 2.5-10 mm fed in at the floor at
    // 2,000/s into 4 cm of water in a 16 cm cube; coke 0.375-1.25 mm in
    // 8 x 8 x 12 cm with 10 cm of liquid, and 0.15-3 mm in 10 x 10 x 15 cm
    // with 12 cm, released in the liquid.
    if (name == "soap4k") return {name, "soap", Vec3(0, 0, 0), Vec3(0.16, 0.16, 0.16), 0.04, 1.25e-3, 5e-3, 4000, 2000, 2.0, 2.0};
    if (name == "coke16k") return {name, "coke", Vec3(0, 0, 0), Vec3(0.08, 0.08, 0.12), 0.10, 0.1875e-3, 0.625e-3, 16000, 0, 2.0, 2.0};
    if (name == "coke100k") return {name, "coke", Vec3(0, 0, 0), Vec3(0.10, 0.10, 0.15), 0.12, 0.075e-3, 1.5e-3, 100000, 0, 2.0, 2.0};
    return {};
}

PaperSceneRun::PaperSceneRun(const PaperScene& scene, const Parameters& p, std::uint64_t seed)
    : sc_(scene), foam_(p), liquid_(FlatLiquid::still(scene.level)), box_(scene.lo, scene.hi, true),
      rng_(seed * 0x2545F4914F6CDD1Dull)
{
    if (sc_.feedRate == 0) release();
}

double PaperSceneRun::uniform()
{
    // SplitMix64
    return double(splitMixFinalise(rng_ += splitMixIncrement) >> 11) / double(1ull << 53);
}

Scalar PaperSceneRun::radius() { return sc_.rMin * std::pow(sc_.rMax / sc_.rMin, uniform()); }

long PaperSceneRun::entryFrames() const { return long(std::lround(sc_.entry / frameLength)); }

void PaperSceneRun::release()
{
    // Every bubble at rest at a random place in the liquid, none overlapping
    // (a bubble is given up after 50 tries).
    FreePlaces placer(sc_.rMax);
    std::vector<Vec3> x;
    std::vector<Scalar> r;
    for (std::size_t k = 0; k < sc_.bubbles; ++k) place(placer, radius(), true, x, r);
    foam_.inject(x, std::vector<Vec3>(x.size(), Vec3::Zero()), r);
}

void PaperSceneRun::feed()
{
    // The frame's share of the feed, at rest on the floor, spread over it.
    const std::size_t due = std::min(sc_.bubbles, std::size_t(std::lround(sc_.feedRate * (frames_ + 1) * frameLength)));
    const Bubbles& b = foam_.bubbles();
    FreePlaces floor(sc_.rMax);
    for (std::size_t i = 0; i < b.size(); ++i)
        if (b.x[i].z() < 3 * sc_.rMax) floor.add(b.x[i], b.r[i]);
    std::vector<Vec3> x;
    std::vector<Scalar> r;
    for (; fed_ < due; ++fed_) place(floor, radius(), false, x, r);
    foam_.inject(x, std::vector<Vec3>(x.size(), Vec3::Zero()), r);
}

template <class P>
void PaperSceneRun::place(P& placer, Scalar rk, bool inLiquid, std::vector<Vec3>& x, std::vector<Scalar>& r)
{
    // Up to 50 tries at a free place: anywhere in the liquid, or on the floor.
    for (int t = 0; t < 50; ++t)
    {
        const Scalar cx = sc_.lo[0] + rk + uniform() * (sc_.hi[0] - sc_.lo[0] - 2 * rk);
        const Scalar cy = sc_.lo[1] + rk + uniform() * (sc_.hi[1] - sc_.lo[1] - 2 * rk);
        const Scalar cz = inLiquid ? sc_.lo[2] + rk + uniform() * (sc_.level - sc_.lo[2] - 2 * rk) : sc_.lo[2] + 1.01 * rk;
        const Vec3 c(cx, cy, cz);
        if (!placer.free(c, rk)) continue;
        placer.add(c, rk);
        x.push_back(c);
        r.push_back(rk);
        return;
    }
}

StepStats PaperSceneRun::frame()
{
    if (frames_ == entryFrames())
    {
        Parameters q = foam_.parameters();
        q.burstRate = 0;
        foam_.setParameters(q);
    }
    if (sc_.feedRate > 0 && !resting()) feed();
    const StepStats st = foam_.advance(&liquid_, &box_, frameLength);
    ++frames_;
    return st;
}

FrameCheck PaperSceneRun::check(bool volumes) const
{
    FrameCheck c;
    const Bubbles& b = foam_.bubbles();
    const std::size_t n = b.size();
    if (!n) return c;
    const Parameters& p = foam_.parameters();
    // A bubble carried by a larger one it touches rises at the pair's speed.
    std::vector<Scalar> req(n), vt(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        req[i] = std::cbrt(3 * b.V0[i] / (4 * pi));
        vt[i] = terminalVelocity(p, req[i]);
    }
    // With a drag of its own on every bubble, a cluster that rises as one
    // cannot outrun the fastest of its members: the bound is the largest v_t
    // of the bubble's cluster (connected by contacts, and by the films of
    // neighbours closing in, Topology::approaching).
    std::vector<std::int32_t> root(n);
    for (std::size_t i = 0; i < n; ++i) root[i] = std::int32_t(i);
    auto find = [&](std::int32_t i) {
        while (root[i] != i) i = root[i] = root[root[i]];
        return i;
    };
    for (const auto* pairs : {&foam_.topology().contacts, &foam_.topology().approaching})
        for (const auto& [i, j] : *pairs)
            if (std::size_t(std::max(i, j)) < n) root[find(i)] = find(j);
    // Clusters stepped apart have no place in the foam's topology: balls
    // whose gap is below the smaller diameter are joined here from the
    // positions alone.  Within it the squeeze of the liquid between them,
    // 6 pi mu R*^2 / gap, is at least half the smaller bubble's Stokes drag:
    // pushed ahead of a larger bubble, or swept aside by it, it moves at a
    // good part of the larger one's speed.
    // Cells of 4 rMax: two balls joined are closer than r_i + r_j + 2 min.
    const FreePlaces balls(b, 2 * *std::max_element(b.r.begin(), b.r.end()));
    for (std::size_t i = 0; i < n; ++i)
        balls.forNear(b.x[i], [&](std::size_t j, Scalar d, Scalar rj) {
            if (j != i && d < b.r[i] + rj + 2 * std::min(b.r[i], rj)) root[find(std::int32_t(i))] = find(std::int32_t(j));
        });
    std::vector<Scalar> vtCluster(n, 0);
    for (std::size_t i = 0; i < n; ++i) vtCluster[find(i)] = std::max(vtCluster[find(i)], vt[i]);
    // The liquid round the bubbles, still but for the flow they induce.
    std::vector<Scalar> phi(n);
    for (std::size_t i = 0; i < n; ++i) phi[i] = b.x[i].z() - sc_.level;
    std::vector<Vec3> flow;
    inducedFlow(b, phi, {}, p.dragCoefficient > 0 ? p.inducedFlow : 0, flow);
    std::size_t restless = 0;
    std::vector<Scalar> tops, diam;
    for (std::size_t i = 0; i < n; ++i)
    {
        const Scalar s = b.v[i].norm(), q = s / vt[i];
        if (q > c.speedRatio)
        {
            c.speedRatio = q;
            c.fastestHeight = b.x[i].z() - sc_.level;
            c.fastestRadius = b.r[i];
            c.fastestClass = b.cls[i];
        }
        c.speedRatioCluster = std::max(c.speedRatioCluster, s / vtCluster[find(i)]);
        c.slipRatio = std::max(c.slipRatio, (b.v[i] - flow[i]).norm() / vt[i]);
        restless += s > req[i];
        if (b.x[i].z() > sc_.level - b.r[i])
        {
            tops.push_back(b.x[i].z() + b.r[i] - sc_.level);
            diam.push_back(2 * req[i]);
        }
    }
    c.restless = Scalar(restless) / n;
    if (!tops.empty()) c.layers = percentile(tops, 0.99) / percentile(diam, 0.5);
    if (volumes)
    {
        Topology t;
        makePowerDiagramGeometry(false)->compute(b, true, false, t);
        std::vector<Scalar> err(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            err[i] = std::abs(t.volumes[i] - b.V0[i]) / b.V0[i];
            c.belowHalf += t.volumes[i] < 0.5 * b.V0[i];
        }
        c.hidden = t.hidden.size();
        c.volP50 = percentile(err, 0.5);
        c.volP99 = percentile(err, 0.99);
        c.volMax = *std::max_element(err.begin(), err.end());
    }
    return c;
}

} // namespace froth
