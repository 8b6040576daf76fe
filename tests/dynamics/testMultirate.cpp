// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Multirate sub-steps (froth/BubbleFoam.h, BubbleFoamMultirate.cpp): the
// overlap geometry of a fast region against all pairs (kept across steps,
// along the bubbles' paths), the limits' marks,
// a given velocity in the solve, and a small bubble shot into a cluster,
// stepped with and without a fast region of its own.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <utility>

#include "froth/AnalyticFields.h"
#include "froth/BallGeometry.h"
#include "froth/BubbleFoam.h"
#include "froth/LinearSystem.h"
#include "froth/StepLimits.h"

using namespace froth;

namespace {

void add(Bubbles& b, const Vec3& x, const Vec3& v, Scalar r)
{
    b.push(BubbleId(b.size()), x, v, r, 4.0 / 3.0 * pi * r * r * r, -1);
}

// n bubbles at rest in a cube of the given side, radii log-uniform over
// 20:1 (0.1-2 mm), as in the coke 100K scene.
Bubbles swarm(unsigned seed, int n, Scalar side)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<Scalar> u(0, 1);
    Bubbles b;
    for (int k = 0; k < n; ++k)
        add(b, Vec3(u(rng), u(rng), u(rng)) * side, Vec3::Zero(), 1e-4 * std::pow(20.0, u(rng)));
    return b;
}

using Pairs = std::vector<std::pair<std::int32_t, std::int32_t>>;

// Does a geometry kept across steps find the pairs a fresh one finds now?
// Counts the steps whose contacts differ from the first step's.
::testing::AssertionResult asFresh(Geometry& kept, const Bubbles& b, int step, Pairs& first, std::size_t& changed)
{
    Topology a, f;
    kept.compute(b, false, false, a);
    makeOverlapGeometry()->compute(b, false, false, f);
    if (a.contacts != f.contacts || a.weakNeighbours != f.weakNeighbours)
        return ::testing::AssertionFailure() << "step " << step << ": other pairs than a fresh search's";
    if (step == 0) first = f.contacts;
    else changed += f.contacts != first;
    return ::testing::AssertionSuccess();
}

} // namespace

TEST(Multirate, OverlapGeometryFindsEveryPairAsAllPairsDo)
{
    const Bubbles b = swarm(7, 800, 0.02);
    Topology t;
    makeOverlapGeometry()->compute(b, false, false, t);
    std::set<std::pair<int, int>> contacts, weak;
    for (std::size_t i = 0; i < b.size(); ++i)
        for (std::size_t j = i + 1; j < b.size(); ++j)
        {
            const Scalar d = (b.x[i] - b.x[j]).norm(), s = b.r[i] + b.r[j];
            if (d < s) contacts.emplace(int(i), int(j));
            else if (d < 2 * s) weak.emplace(int(i), int(j));
        }
    ASSERT_GT(contacts.size(), 50u);
    const std::set<std::pair<int, int>> gotContacts(t.contacts.begin(), t.contacts.end()),
        gotWeak(t.weakNeighbours.begin(), t.weakNeighbours.end());
    EXPECT_EQ(gotContacts, contacts);
    EXPECT_EQ(gotWeak, weak);
    EXPECT_EQ(gotContacts.size(), t.contacts.size()); // each pair once
    EXPECT_EQ(gotWeak.size(), t.weakNeighbours.size());
    EXPECT_FALSE(t.hasVolumes);
}

TEST(Multirate, OverlapGeometryKeptAcrossStepsFindsWhatAFreshOneFinds)
{
    // One geometry over many short steps (its list of pairs within reach
    // kept while it holds) against a fresh one at every step: the same
    // contacts and weak neighbours, in the same order, through moves that
    // stay within its margin, moves past it, and a radius that changes.
    Bubbles b = swarm(11, 600, 0.015);
    std::mt19937 rng(12);
    std::uniform_real_distribution<Scalar> u(0, 1);
    std::vector<Vec3> drift(b.size());
    for (auto& d : drift) d = Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
    const auto kept = makeOverlapGeometry();
    std::size_t changed = 0;
    Pairs first;
    for (int step = 0; step < 40; ++step)
    {
        // Steps of up to 0.4 mm (about a fifth of the largest radius) per
        // bubble, and one bubble growing at step 20.
        for (std::size_t i = 0; i < b.size(); ++i) b.x[i] += 4e-4 * drift[i];
        if (step == 20) b.r[7] *= 1.5;
        ASSERT_TRUE(asFresh(*kept, b, step, first, changed));
    }
    EXPECT_GT(changed, 10u); // the contacts did change over the steps
}

TEST(Multirate, OverlapGeometryAlongThePathsFindsWhatAFreshOneFinds)
{
    // The pairs searched once along the bubbles' paths over a horizon, then
    // kept while each bubble stays near its path, against a fresh search at
    // every step: bubbles that follow their velocities, a fast one whose
    // path crosses the swarm, one that turns off its path half-way, and one
    // so fast that its path spans the swarm many times (tested against all).
    Bubbles b = swarm(13, 600, 0.015);
    std::mt19937 rng(14);
    std::uniform_real_distribution<Scalar> u(0, 1);
    for (auto& v : b.v) v = 0.05 * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
    b.v[3] = Vec3(0.6, 0, 0);
    b.x[9] = Vec3(0.002, 0.004, 0.0075);
    b.r[9] = 1.5e-3;
    b.v[9] = Vec3(0, 0.2, 0);
    b.x[17] = Vec3(0.0075, 0.0075, 0.0075);
    b.r[17] = 1.5e-3;
    b.v[17] = Vec3(0, 0, 1000);
    const Scalar horizon = 0.02;
    const int steps = 20;
    const auto kept = makeOverlapGeometry(horizon);
    std::size_t changed = 0;
    Pairs first;
    for (int step = 0; step < steps; ++step)
    {
        ASSERT_TRUE(asFresh(*kept, b, step, first, changed));
        if (step == steps / 2) b.v[9] = Vec3(1.0, 0, 0);
        for (std::size_t i = 0; i < b.size(); ++i) b.x[i] += (horizon / steps) * b.v[i];
    }
    EXPECT_GT(changed, 5u); // the contacts did change over the steps
}

TEST(Multirate, LimitsMarkTheBubblesOfEveryBrokenConstraint)
{
    // A chain of four touching bubbles in the liquid; the second closes on
    // the first fast.
    const Scalar r = 1e-3;
    Bubbles b;
    for (int k = 0; k < 4; ++k) add(b, Vec3(1.9 * r * k, 0, 0), Vec3::Zero(), r);
    b.cls.assign(4, BubbleClass::liquid);
    b.v[1] = Vec3(-0.1, 0, 0);
    Topology t;
    t.contacts = {{0, 1}, {1, 2}, {2, 3}};
    const BubbleSamples s;
    StepLimits limits;
    limits.build(b, t, s, 0.5);
    const Vector dv = Vector::Zero(12);
    const Scalar h = 0.01; // 1 mm of relative motion: twice the allowance
    EXPECT_FALSE(limits.fits(b.v, dv, 1, h, 1));
    std::vector<std::uint8_t> mark(4, 0);
    EXPECT_EQ(limits.failing(b.v, dv, 1, h, 1, false, mark), 3u); // pairs (0, 1) and (1, 2)
    EXPECT_EQ(mark, (std::vector<std::uint8_t>{1, 1, 1, 0}));
    EXPECT_TRUE(limits.fits(b.v, dv, 1, 0.4 * h, 1));
    // No broken constraint allowed: the step that fits; three: the first.
    EXPECT_DOUBLE_EQ(limits.factorAllowing(b.v, dv, 1, h, 1, {1.0, 0.7, 0.45, 0.3}, false, 0), 0.45);
    EXPECT_DOUBLE_EQ(limits.factorAllowing(b.v, dv, 1, h, 1, {1.0, 0.7, 0.45, 0.3}, false, 3), 1.0);
    // Pinned: the pair of two given bubbles limits nothing.
    limits.build(b, t, s, 0.5, {1, 1, 0, 0});
    mark.assign(4, 0);
    EXPECT_EQ(limits.failing(b.v, dv, 1, h, 1, false, mark), 2u); // (1, 2) only
    EXPECT_EQ(mark, (std::vector<std::uint8_t>{0, 1, 1, 0}));
}

TEST(Multirate, AGivenVelocityHoldsInTheSolve)
{
    // Two bubbles pressed together: the first's velocity is given.
    Parameters p = Parameters::preset("coke");
    const Scalar r = 1e-3;
    Bubbles b;
    add(b, Vec3(0, 0, 0), Vec3(0.01, 0, 0), r);
    add(b, Vec3(1.8 * r, 0, 0), Vec3::Zero(), r);
    Topology t;
    t.contacts = {{0, 1}};
    BubbleSamples s;
    s.submerged.assign(2, 1);
    s.surfaceWeight.assign(2, 0);
    s.phi.assign(2, -1);
    s.gradPhi.assign(2, Vec3::UnitZ());
    ForceAccumulator f;
    const ForceInput in{b, t, s, p, b.V0, 0.01};
    computeForces(in, f);
    const std::vector<Scalar> mass{inertialMass(p, b.V0[0], 1), inertialMass(p, b.V0[1], 1)};
    LinearSystem sys;
    sys.assemble(b, t, f, mass, 0.01);
    const std::vector<Mat3> P{Mat3::Identity(), Mat3::Zero()};
    const std::vector<Vec3> target{Vec3(0.02, 0.005, 0), Vec3::Zero()};
    sys.constrain(b, P, mass, &target);
    Vector dv;
    ASSERT_TRUE(sys.solve(p, Vector::Zero(6), dv).converged);
    EXPECT_LT((b.v[0] + dv.segment<3>(0) - target[0]).norm(), 1e-12);
    // The other answers the push: it moves away from the first.
    EXPECT_GT(dv(3), 0);
}

namespace {

struct ShotResult
{
    int substeps = 0;
    std::size_t fastRegions = 0, fastSteps = 0;
    Scalar tinyStart = 0, tinyHeight = 0; // mean height of the small bubbles
    Vec3 far;
    Scalar maxSpeed = 0, clusterSpeed = 0;
    bool balanced = false;
};

// A cluster of 7 x 7 x 6 touching 1 mm bubbles rising at their terminal
// velocity deep in a still liquid into ten 0.1 mm ones at rest above it: the
// small ones, pushed ahead and sliding round the large ones, limit the step
// of all unless they step on their own.
ShotResult shoot(bool multirate, Scalar maxStep = 0)
{
    Parameters p = Parameters::preset("coke");
    if (maxStep > 0) p.maxStep = maxStep;
    p.burstRate = 0;
    p.hangingTime = 0;
    p.multirate = multirate;
    // The partition's error alone: full, undamped volume passes at any step
    // (half passes at the cluster's long steps restore the squeezed small
    // bubbles more slowly, and they end 5 % of their rise lower).
    p.volumePassShare = 1;
    p.volumeDamping = 0;
    BubbleFoam foam(p);
    const Scalar R = 1e-3, r = 1e-4, vt = terminalVelocity(p, R), z0 = -0.05;
    for (int i = 0; i < 7; ++i)
        for (int j = 0; j < 7; ++j)
            for (int k = 0; k < 6; ++k) foam.inject(Vec3(1.95 * R * i, 1.95 * R * j, z0 + 1.95 * R * k), Vec3(0, 0, vt), R);
    std::vector<BubbleId> tiny;
    for (int k = 0; k < 10; ++k)
        tiny.push_back(foam.inject(Vec3(1.95 * R * (1.5 + 0.4 * k), 1.95 * R * (3 + 0.3 * (k % 3)), z0 + 1.95 * R * 5 + 1.3 * R + 0.2 * R * k),
                                   Vec3::Zero(), r));
    const FlatLiquid liquid = FlatLiquid::still(0);
    ShotResult res;
    for (const BubbleId id : tiny) res.tinyStart += foam.bubbles().x[std::size_t(foam.indexOf(id))].z() / Scalar(tiny.size());
    for (int f = 0; f < 6; ++f)
    {
        const StepStats st = foam.advance(&liquid, nullptr, 1.0 / 60);
        res.substeps += st.substeps;
        res.fastRegions += st.fastRegions;
        res.fastSteps += st.fastSteps;
        for (const Vec3& v : foam.bubbles().v) res.maxSpeed = std::max(res.maxSpeed, v.norm());
    }
    const Bubbles& b = foam.bubbles();
    for (const BubbleId id : tiny) res.tinyHeight += b.x[std::size_t(foam.indexOf(id))].z() / Scalar(tiny.size());
    const auto far = std::size_t(foam.indexOf(BubbleId(7 * 7 * 6 - 1)));
    res.far = b.x[far];
    res.clusterSpeed = vt;
    res.balanced = foam.balanced();
    return res;
}

} // namespace

TEST(Multirate, SmallBubblesMetByARisingClusterStepOnTheirOwn)
{
    // Global steps, multirate, and the reference: steps of 0.1 ms.
    const ShotResult one = shoot(false), own = shoot(true), ref = shoot(false, 1e-4);
    // The global step follows the small bubbles; the fast region's does,
    // and the cluster takes a few long steps.
    EXPECT_GT(own.fastRegions, 0u);
    EXPECT_EQ(one.fastRegions, 0u);
    EXPECT_LT(own.substeps * 2, one.substeps);
    EXPECT_GT(own.fastSteps, std::size_t(own.substeps));
    // The same motion.  The small ones rise as high as the reference puts
    // them to within 3 % of their rise: their neighbours' motion and the
    // flow around them are first order over the cluster's step.  The far
    // corner, away from them, is as close as with the global steps.
    const Scalar rise = ref.tinyHeight - own.tinyStart;
    EXPECT_LT(std::abs(own.tinyHeight - ref.tinyHeight), 0.03 * rise) << own.tinyHeight << " / " << ref.tinyHeight << " (global steps " << one.tinyHeight << ")";
    EXPECT_LT((own.far - ref.far).norm(), 2 * (one.far - ref.far).norm() + 1e-5);
    // No energy from nowhere: nothing outruns the cluster by much.
    EXPECT_LE(own.maxSpeed, 1.2 * own.clusterSpeed);
    EXPECT_TRUE(own.balanced);
}
