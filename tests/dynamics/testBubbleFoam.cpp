// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// The BubbleFoam driver: injection and removal, bookkeeping, ids and hints,
// restart, keyed random numbers, which fields are sampled, walls, bursting
// and coalescing.
#include <gtest/gtest.h>

#include <random>

#include "froth/AnalyticFields.h"
#include "froth/Bursting.h"
#include "froth/BubbleFoam.h"
#include "froth/Random.h"
#include "froth/RandomFoam.h"
#include "froth/SpatialOrder.h"

using namespace froth;

namespace {

Parameters quiet()
{
    Parameters p = Parameters::fromPhysics();
    p.burstRate = 0;
    return p;
}

// A random cluster of n bubbles in a cube of side L.
void cluster(BubbleFoam& foam, int n, Scalar L, unsigned seed, Scalar r0 = 1e-3, Vec3 origin = Vec3::Zero())
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<Scalar> U(0, 1);
    std::vector<Vec3> x, v;
    std::vector<Scalar> r;
    std::vector<Hint> h;
    for (int k = 0; k < n; ++k)
    {
        x.push_back(origin + Vec3(U(rng), U(rng), U(rng)) * L);
        v.push_back(Vec3::Zero());
        r.push_back(r0 * (0.7 + 0.6 * U(rng)));
        h.push_back(1000 + k);
    }
    foam.inject(x, v, r, &h);
}

} // namespace

TEST(BubbleFoam, InjectionValidatesAndCounts)
{
    BubbleFoam foam(quiet());
    EXPECT_THROW(foam.inject(Vec3(0, 0, 0), Vec3::Zero(), -1e-3), InvalidInput);
    EXPECT_THROW(foam.inject(Vec3(NAN, 0, 0), Vec3::Zero(), 1e-3), InvalidInput);
    EXPECT_THROW(foam.inject(Vec3(0, 0, 0), Vec3(INFINITY, 0, 0), 1e-3), InvalidInput);
    // Lengths that differ (spelled out: braces alone pick the one-bubble overload, v = Vec3{} unset).
    EXPECT_THROW(foam.inject(std::vector<Vec3>{Vec3::Zero()}, std::vector<Vec3>{}, std::vector<Scalar>{1e-3}),
                 InvalidInput);
    try { foam.inject(Vec3(0, 0, 0), Vec3::Zero(), 0.0); FAIL(); }
    catch (const InvalidInput& e) { EXPECT_NE(std::string(e.what()).find("radius"), std::string::npos); }
    EXPECT_EQ(foam.bubbles().size(), 0u); // nothing added on error
    const BubbleId a = foam.inject(Vec3(0, 0, 0), Vec3::Zero(), 1e-3, 7);
    const BubbleId b = foam.inject(Vec3(1, 0, 0), Vec3::Zero(), 1e-3, 8);
    EXPECT_NE(a, b);
    EXPECT_EQ(foam.counters().injected, 2u);
    EXPECT_TRUE(foam.balanced());
    EXPECT_THROW(foam.advance(nullptr, nullptr, -1), InvalidInput);
    EXPECT_THROW(foam.advance(nullptr, nullptr, NAN), InvalidInput);
}

TEST(BubbleFoam, ParametersAreValidatedWithTheirName)
{
    Parameters p = quiet();
    p.wetness = 1.5;
    try { BubbleFoam f(p); FAIL(); }
    catch (const InvalidInput& e) { EXPECT_NE(std::string(e.what()).find("wetness"), std::string::npos); }
    p = quiet();
    p.stiffness = -1;
    EXPECT_THROW(BubbleFoam f(p), InvalidInput);
    p = quiet();
    p.pcgTolerance = NAN;
    EXPECT_THROW(BubbleFoam f(p), InvalidInput);
    PhysicalProperties q;
    q.sigma = 0;
    EXPECT_THROW(Parameters::fromPhysics(q), InvalidInput);
    EXPECT_THROW(Parameters::preset("lemonade"), InvalidInput);
    for (const auto& name : Parameters::presetNames()) EXPECT_NO_THROW(Parameters::preset(name).validate()) << name;
}

TEST(BubbleFoam, PhysicalDefaultsGiveRealisticRiseSpeed)
{
    // A 1 mm air bubble in still water rises at 0.1 - 0.3 m/s.
    BubbleFoam foam(quiet());
    foam.inject(Vec3(0, 0, 0), Vec3::Zero(), 1e-3);
    const FlatLiquid deep = FlatLiquid::still(10);
    foam.advance(&deep, nullptr, 0.5);
    const Scalar v = foam.bubbles().v[0].z();
    EXPECT_GT(v, 0.1);
    EXPECT_LT(v, 0.3);
}

TEST(BubbleFoam, RemovalIsCountedAndKeepsIdsAndHints)
{
    BubbleFoam foam(quiet());
    cluster(foam, 50, 8e-3, 1);
    std::vector<BubbleId> gone{foam.bubbles().id[3], foam.bubbles().id[10], 999999};
    EXPECT_EQ(foam.remove(gone, Removal::left), 2u);
    EXPECT_EQ(foam.remove({foam.bubbles().id[0]}, Removal::killed), 1u);
    EXPECT_THROW(foam.remove({foam.bubbles().id[0]}, Removal::burst), InvalidInput);
    EXPECT_EQ(foam.counters().left, 2u);
    EXPECT_EQ(foam.counters().killed, 1u);
    EXPECT_TRUE(foam.balanced());
    for (std::size_t i = 0; i < foam.bubbles().size(); ++i)
        EXPECT_EQ(foam.bubbles().hint[i], Hint(1000 + foam.bubbles().id[i])); // ids were 0..49 in order
    EXPECT_EQ(foam.indexOf(gone[0]), -1);
}

TEST(BubbleFoam, FieldsThatAreNotNeededAreNotSampled)
{
    Parameters p = quiet();
    p.dragCoefficient = 0; p.liquidAdhesion = 0; p.weakAttraction = 0; p.solidAttraction = 0;
    p.solidAdhesion = 0; p.walls = false;
    BubbleFoam foam(p);
    const FieldNeeds n = foam.needs();
    EXPECT_FALSE(n.liquidVelocity);
    EXPECT_FALSE(n.sphereSamples);
    EXPECT_FALSE(n.solid);
    cluster(foam, 20, 5e-3, 2);
    const FlatLiquid liquid = FlatLiquid::still(2.5e-3);
    const BoxContainer box(Vec3(-1, -1, -1), Vec3(1, 1, 1));
    foam.advance(&liquid, &box, 0.01);
    EXPECT_EQ(liquid.sphereQueries, 0u);
    EXPECT_EQ(liquid.velocityQueries, 0u);
    EXPECT_EQ(box.queries, 0u);
    EXPECT_GT(liquid.centreQueries, 0u);

    p.liquidAdhesion = 0.45;
    p.dragCoefficient = 0.5;
    p.walls = true;
    BubbleFoam f2(p);
    EXPECT_TRUE(f2.needs().sphereSamples && f2.needs().liquidVelocity && f2.needs().solid);
}

TEST(BubbleFoam, BookkeepingExactWithBurstMergeAndRemoval)
{
    Parameters p = Parameters::fromPhysics();
    p.burstRate = 200; // fast, so that both bursts and merges happen
    BubbleFoam foam(p);
    const FlatLiquid liquid = FlatLiquid::still(0);
    cluster(foam, 300, 6e-3, 3, 1e-3, Vec3(0, 0, -2e-3));
    for (int s = 0; s < 60; ++s)
    {
        std::unordered_map<BubbleId, Scalar> before; // id -> V0 at the step's start
        for (std::size_t i = 0; i < foam.bubbles().size(); ++i) before[foam.bubbles().id[i]] = foam.bubbles().V0[i];
        const StepStats st = foam.advance(&liquid, nullptr, 0.01);
        ASSERT_TRUE(foam.balanced()) << "step " << s;
        ASSERT_EQ(st.total.injected, st.alive + st.total.burst + st.total.merged + st.total.left + st.total.killed);
        // The survivors are bubbles of the step's start, each once; every
        // bubble gone burst or merged.
        const Bubbles& b = foam.bubbles();
        std::unordered_map<BubbleId, Scalar> after;
        for (std::size_t i = 0; i < b.size(); ++i)
        {
            ASSERT_EQ(before.count(b.id[i]), 1u) << "step " << s << ": bubble " << b.id[i] << " is new";
            after[b.id[i]] = b.V0[i];
        }
        ASSERT_EQ(after.size(), b.size()) << "step " << s << ": an id is repeated";
        ASSERT_EQ(before.size() - b.size(), st.delta.burst + st.delta.merged) << "step " << s;
        // Gas volume: merges keep it; bursts lose the burst bubbles' volume
        // (with what merged into them), so part of the volume of the bubbles
        // gone, all of it without merges.
        Scalar was = 0, now = 0, gone = 0;
        for (const auto& [id, v] : before)
        {
            was += v;
            if (!after.count(id)) gone += v;
        }
        for (const auto& [id, v] : after) now += v;
        const Scalar lost = was - now, tol = 1e-12 * was;
        if (st.delta.burst == 0) ASSERT_NEAR(lost, 0, tol) << "step " << s;
        else if (st.delta.merged == 0) ASSERT_NEAR(lost, gone, tol) << "step " << s;
        else
        {
            ASSERT_GT(lost, 0) << "step " << s;
            ASSERT_LE(lost, gone + tol) << "step " << s;
        }
        for (std::size_t i = 0; i < b.size(); ++i)
            ASSERT_TRUE(b.x[i].allFinite() && std::isfinite(b.r[i]));
        // A removal is counted as left and takes exactly its bubble's volume.
        if (s % 20 == 0)
        {
            const std::uint64_t left = foam.counters().left;
            const Scalar V = b.V0[0];
            ASSERT_EQ(foam.remove({b.id[0]}, Removal::left), 1u);
            ASSERT_EQ(foam.counters().left, left + 1);
            Scalar rest = 0;
            for (Scalar v : foam.bubbles().V0) rest += v;
            ASSERT_NEAR(rest, now - V, tol);
        }
    }
    EXPECT_GT(foam.counters().burst, 0u);
    EXPECT_GT(foam.counters().merged, 0u);
    EXPECT_TRUE(foam.balanced());
}

TEST(BubbleFoam, CoalescenceConservesGasVolumeAndMomentum)
{
    // A merged bubble takes the two bubbles' gas volume V0 and their
    // volume-weighted velocity (BubbleFoam::topologyChanges): the foam's sums of V0
    // and of V0 v do not change.  No forces, so that nothing else changes a
    // velocity, and distinct velocities, so that a wrong weighting shows:
    // in a step without bursts both sums stay to round-off; a burst loses
    // gas.
    Parameters p = quiet();
    p.stiffness = 0; p.weakAttraction = 0; p.dragCoefficient = 0; p.buoyancy = false; p.gravity = false;
    p.liquidAdhesion = 0; p.solidAdhesion = 0; p.solidAttraction = 0; p.viscousDamping = 0; p.laplacianDamping = 0;
    p.filmDamping = 0;
    p.burstRate = 100; // slow enough for steps with merges and no burst
    BubbleFoam foam(p);
    std::mt19937 rng(4);
    std::uniform_real_distribution<Scalar> U(0, 1);
    std::vector<Vec3> x, v;
    std::vector<Scalar> r;
    for (int k = 0; k < 200; ++k)
    {
        x.push_back(Vec3(U(rng), U(rng), U(rng)) * 4e-3);
        v.push_back((Vec3(U(rng), U(rng), U(rng)) - Vec3(0.5, 0.5, 0.5)) * 0.02); // < 0.25 radii a step
        r.push_back(1e-3 * (0.7 + 0.6 * U(rng)));
    }
    foam.inject(x, v, r);
    int mergeOnly = 0;
    for (int s = 0; s < 60; ++s)
    {
        const Bubbles& b = foam.bubbles();
        Scalar V = 0, scale = 0;
        Vec3 P = Vec3::Zero();
        for (std::size_t i = 0; i < b.size(); ++i)
        {
            V += b.V0[i];
            P += b.V0[i] * b.v[i];
            scale += b.V0[i] * b.v[i].norm();
        }
        const StepStats st = foam.advance(nullptr, nullptr, 0.01);
        Scalar Vnow = 0;
        Vec3 Pnow = Vec3::Zero();
        for (std::size_t i = 0; i < b.size(); ++i)
        {
            Vnow += b.V0[i];
            Pnow += b.V0[i] * b.v[i];
        }
        if (st.delta.burst == 0)
        {
            EXPECT_NEAR(Vnow, V, 1e-12 * V) << "step " << s;
            EXPECT_LE((Pnow - P).norm(), 1e-12 * scale) << "step " << s << ": merges " << st.delta.merged;
            if (st.delta.merged > 0) ++mergeOnly;
        }
        else EXPECT_LT(Vnow, V) << "step " << s;
    }
    EXPECT_GT(foam.counters().merged, 0u);
    EXPECT_GT(mergeOnly, 0); // the momentum check saw merges
}

TEST(BubbleFoam, RandomNumbersAreKeyedNotOrdered)
{
    EXPECT_EQ(uniform01(1, 2, 3), uniform01(1, 2, 3));
    EXPECT_NE(uniform01(1, 2, 3), uniform01(1, 3, 2));
    EXPECT_NE(uniform01(2, 2, 3), uniform01(1, 2, 3));
    double m = 0;
    for (int k = 0; k < 100000; ++k) m += uniform01(7, k, 11);
    EXPECT_NEAR(m / 100000, 0.5, 0.005);
}

TEST(BubbleFoam, BurstLawsAgreeAtTheReferenceStep)
{
    Parameters p;
    p.burstRate = 0.5;
    p.burstReferenceStep = 0.01;
    // Survival over n steps of h_ref under both laws.
    for (BurstLaw law : {BurstLaw::paper, BurstLaw::hazard})
    {
        p.burstLaw = law;
        double S = 1;
        for (int k = 0; k < 300; ++k) S *= 1 - burstProbability(p, 1e-3, k * 0.01, 0.01);
        EXPECT_NEAR(S, hazardSurvival(p, 1e-3, 3.0), 1e-9);
    }
    // Hazard law: the same survival at any h.
    p.burstLaw = BurstLaw::hazard;
    for (Scalar h : {0.001, 0.004, 0.03})
    {
        double S = 1;
        const int n = int(std::lround(3.0 / h));
        for (int k = 0; k < n; ++k) S *= 1 - burstProbability(p, 1e-3, k * h, h);
        EXPECT_NEAR(S, hazardSurvival(p, 1e-3, 3.0), 1e-9) << h;
    }
}

TEST(BubbleFoam, PairsSettleAtTheRestLengthOfTheirHeight)
{
    // Springs and damping only (method.md §9, two bubbles converge to
    // |d| = l_12), with the wetness varying with height: a pair high above
    // the surface settles at the dry rest length, one in the liquid at the
    // wet one, a pair straddling the drainage height at the mean wetness.
    Parameters p;
    p.stiffness = 4;
    p.wetness = 0.6;
    p.dryWetness = 0.1;
    p.drainageHeight = 0.01;
    p.liquidAdhesion = 0; p.dragCoefficient = 0; p.buoyancy = false; p.gravity = false;
    p.weakAttraction = 0; p.volumeCorrection = 0; p.burstRate = 0;
    p.viscousDamping = 2e-4; p.laplacianDamping = 0;
    const Scalar r = 1e-3;
    BubbleFoam foam(p);
    const Scalar zDry = 0.05, zWet = -0.05, zMid = 0.005; // phi: dry, wet, half way
    for (Scalar z : {zDry, zWet})
    {
        foam.inject(Vec3(0, 0, z), Vec3::Zero(), r);
        foam.inject(Vec3(1.9 * r, 0, z), Vec3::Zero(), r);
    }
    foam.inject(Vec3(0.1, 0, zMid), Vec3::Zero(), r);   // a horizontal pair at phi = H/2
    foam.inject(Vec3(0.1 + 1.9 * r, 0, zMid), Vec3::Zero(), r);
    const FlatLiquid liquid = FlatLiquid::still(0);
    for (int s = 0; s < 100; ++s) foam.advance(&liquid, nullptr, 0.02);
    const auto& x = foam.bubbles().x;
    EXPECT_NEAR((x[0] - x[1]).norm(), restLength(r, r, 0.1), 1e-3 * r);
    EXPECT_NEAR((x[2] - x[3]).norm(), restLength(r, r, 0.6), 1e-3 * r);
    EXPECT_NEAR((x[4] - x[5]).norm(), restLength(r, r, 0.35), 1e-3 * r);
}

TEST(BubbleFoam, WallBurstFactorScalesTheHazardAndStaysStepIndependent)
{
    Parameters p;
    p.burstRate = 0.5;
    p.burstReferenceStep = 0.01;
    EXPECT_EQ(burstFactor(p, 1e-3, 0.5e-3), 1.0);   // default: no wall effect
    p.wallBurstFactor = 0.25;
    EXPECT_EQ(burstFactor(p, 1e-3, 0.5e-3), 0.25);  // touching
    EXPECT_EQ(burstFactor(p, 1e-3, 1.5e-3), 1.0);   // clear of it
    p.wallBurstDistance = 1e-3;
    EXPECT_EQ(burstFactor(p, 1e-3, 1.5e-3), 0.25);  // within the distance
    EXPECT_EQ(burstFactor(p, 1e-3, INFINITY), 1.0); // no solid
    EXPECT_EQ(burstFactor(p, 1e-3, NAN), 1.0);
    // Survival at the wall is S^factor, at every h (hazard law).
    for (Scalar h : {0.001, 0.004, 0.01, 0.03})
    {
        double S = 1;
        const int n = int(std::lround(3.0 / h));
        for (int k = 0; k < n; ++k) S *= 1 - burstProbability(p, 1e-3, k * h, h, 0.25);
        EXPECT_NEAR(S, std::pow(hazardSurvival(p, 1e-3, 3.0), 0.25), 1e-9) << h;
        EXPECT_NEAR(S, hazardSurvival(p, 1e-3, 3.0, 0.25), 1e-9) << h;
    }
    EXPECT_EQ(burstProbability(p, 1e-3, 1.0, 0.01, 0), 0.0); // factor 0: never at walls
    Parameters bad = p;
    bad.wallBurstFactor = -1;
    try { bad.validate(); FAIL(); }
    catch (const InvalidInput& e) { EXPECT_NE(std::string(e.what()).find("wallBurstFactor"), std::string::npos); }
    bad = p;
    bad.wallBurstDistance = INFINITY;
    EXPECT_THROW(bad.validate(), InvalidInput);
}

TEST(BubbleFoam, FewerBurstsAtTheWalls)
{
    // Floating bubbles far apart, a row against the wall x = 0 and a row in
    // the open: with wallBurstFactor 0.2 the wall row survives as S^0.2.
    // Counted with the keyed draws, so the numbers are exact for the seed.
    // No capillary attraction: it gathers each row into clusters and pulls
    // the rows together within the second, so bubbles would change rows.
    Parameters p = Parameters::fromPhysics();
    p.burstRate = 40;
    p.coalesce = false;
    p.wallBurstFactor = 0.2;
    p.weakAttraction = 0;
    p.solidAttraction = 0;
    const Scalar r = 1e-3;
    BubbleFoam foam(p);
    const int n = 150;
    for (int k = 0; k < n; ++k) foam.inject(Vec3(0.5 * r, 5 * r * k, 0), Vec3::Zero(), r);      // at the wall
    for (int k = 0; k < n; ++k) foam.inject(Vec3(0.05, 5 * r * k, 0), Vec3::Zero(), r);         // in the open
    const FlatLiquid liquid = FlatLiquid::still(0);
    const BoxContainer box(Vec3(0, -0.01, -0.1), Vec3(0.1, 1, 0.1), true);
    const Scalar T = 1.0;
    foam.advance(&liquid, &box, T);
    int wall = 0, open = 0;
    for (std::size_t i = 0; i < foam.bubbles().size(); ++i)
    {
        (foam.bubbles().id[i] < BubbleId(n) ? wall : open)++; // the wall row was injected first
        EXPECT_EQ(foam.bubbles().x[i].x() < 0.025, foam.bubbles().id[i] < BubbleId(n)) << "a bubble changed rows";
    }
    const double S = hazardSurvival(p, r, T);
    EXPECT_NEAR(double(open) / n, S, 0.12);
    EXPECT_NEAR(double(wall) / n, std::pow(S, 0.2), 0.12);
    EXPECT_GT(wall, open + n / 4);
    EXPECT_TRUE(foam.balanced());
}

void restartReproducesTheRun(int volumePasses)
{
    Parameters p = Parameters::fromPhysics();
    p.burstRate = 50;
    // Two passes: the last pass's geometry serves the next sub-step within
    // an advance, never across one (it is not part of the state).
    p.volumePasses = volumePasses;
    const FlatLiquid liquid = FlatLiquid::still(0);
    auto make = [&] {
        auto f = std::make_unique<BubbleFoam>(p);
        cluster(*f, 150, 5e-3, 5, 1e-3, Vec3(0, 0, -2e-3));
        return f;
    };
    auto a = make();
    for (int s = 0; s < 10; ++s) a->advance(&liquid, nullptr, 0.01);
    const BubbleFoam::State mid = a->state();
    for (int s = 0; s < 10; ++s) a->advance(&liquid, nullptr, 0.01);
    BubbleFoam b(p);
    b.restore(mid);
    for (int s = 0; s < 10; ++s) b.advance(&liquid, nullptr, 0.01);
    ASSERT_EQ(a->bubbles().id, b.bubbles().id);
    for (std::size_t i = 0; i < b.bubbles().size(); ++i)
        EXPECT_LT((a->bubbles().x[i] - b.bubbles().x[i]).norm(), 1e-9) << i;
    EXPECT_EQ(a->counters().burst, b.counters().burst);
    BubbleFoam::State bad = mid;
    bad.counters.injected += 1;
    EXPECT_THROW(b.restore(bad), InvalidInput);
}

// Two volume passes and nothing burst: a loose cluster (with hidden bubbles
// nothing is carried) whose last pass's geometry is carried from advance to
// advance.
namespace {
Parameters twoPasses()
{
    Parameters p = Parameters::fromPhysics();
    p.burstRate = 0;
    p.volumePasses = 2;
    return p;
}
void looseCluster(BubbleFoam& foam) { cluster(foam, 150, 9e-3, 5, 1e-3, Vec3(0, 0, -2e-3)); }
// The same after ten advances of 0.01 s in still liquid.
std::unique_ptr<BubbleFoam> settledLooseCluster(const FlatLiquid& liquid)
{
    auto foam = std::make_unique<BubbleFoam>(twoPasses());
    looseCluster(*foam);
    for (int s = 0; s < 10; ++s) foam->advance(&liquid, nullptr, 0.01);
    return foam;
}
} // namespace

// With two volume passes and nothing burst, the last pass's geometry is
// carried into the next advance: the state holds the radii it measured, and
// a foam restored from it measures that geometry again and takes the same
// steps.  Without them it measures the state as it is, and drifts off.
TEST(BubbleFoam, RestartRemeasuresTheCarriedGeometry)
{
    const Parameters p = twoPasses();
    const FlatLiquid liquid = FlatLiquid::still(0);
    const std::unique_ptr<BubbleFoam> foam = settledLooseCluster(liquid);
    BubbleFoam& a = *foam;
    const BubbleFoam::State mid = a.state();
    ASSERT_EQ(mid.measuredRadii.size(), mid.bubbles.size()) << "no geometry carried";
    Scalar changed = 0;
    for (std::size_t i = 0; i < mid.measuredRadii.size(); ++i)
        changed = std::max(changed, std::abs(mid.measuredRadii[i] - mid.bubbles.r[i]) / mid.bubbles.r[i]);
    EXPECT_GT(changed, 1e-9) << "the last pass changed no radius: the carry is not exercised";
    for (int s = 0; s < 10; ++s) a.advance(&liquid, nullptr, 0.01);
    BubbleFoam b(p), c(p);
    b.restore(mid);
    BubbleFoam::State fresh = mid;
    fresh.measuredRadii.clear();
    c.restore(fresh);
    for (int s = 0; s < 10; ++s)
    {
        b.advance(&liquid, nullptr, 0.01);
        c.advance(&liquid, nullptr, 0.01);
    }
    ASSERT_EQ(a.bubbles().id, b.bubbles().id);
    Scalar offB = 0, offC = 0;
    for (std::size_t i = 0; i < b.bubbles().size(); ++i)
    {
        offB = std::max(offB, (a.bubbles().x[i] - b.bubbles().x[i]).norm());
        offC = std::max(offC, (a.bubbles().x[i] - c.bubbles().x[i]).norm());
    }
    // The restored foam builds its triangulation afresh where the first one
    // kept its own: their volumes differ in round-off, which this loose
    // cluster amplifies to about 2e-8 m over ten advances with one pass
    // (nothing carried).  Measuring the state as it is instead of at the
    // measured radii is a difference of the carry's order, a thousand times
    // more.
    EXPECT_LT(offB, 1e-7);
    EXPECT_GT(offC, 100 * offB) << "the measured radii make no difference";
    BubbleFoam::State bad = mid;
    bad.measuredRadii.pop_back();
    EXPECT_THROW(b.restore(bad), InvalidInput);
    bad = mid;
    bad.measuredRadii[0] = -1;
    EXPECT_THROW(b.restore(bad), InvalidInput);
}

// Two volume passes cost one geometry a sub-step: the second pass measures
// the moved foam with the geometry the next sub-step needs anyway, and the
// interval's last one's is carried into the next interval.  A settled
// cluster with nothing lone and nothing bursting; the state handed out has
// had both passes (its volumes as close as with the old two geometries).
TEST(BubbleFoam, TwoVolumePassesMeasureOneGeometryASubstep)
{
    const FlatLiquid liquid = FlatLiquid::still(0);
    const std::unique_ptr<BubbleFoam> foam = settledLooseCluster(liquid);
    BubbleFoam& a = *foam;
    int substeps = 0, geometries = 0;
    for (int s = 0; s < 10; ++s)
    {
        const StepStats st = a.advance(&liquid, nullptr, 0.04); // more than one sub-step
        ASSERT_EQ(st.lone, 0u);
        substeps += st.substeps;
        geometries += st.geometries;
    }
    ASSERT_GT(substeps, 15);
    EXPECT_EQ(geometries, substeps);
    // The state handed out, measured afresh, against one more pass's worth.
    Topology t;
    makePowerDiagramGeometry(false)->compute(a.bubbles(), true, false, t);
    Scalar worst = 0;
    for (std::size_t i = 0; i < a.bubbles().size(); ++i)
        worst = std::max(worst, std::abs(t.volumes[i] - a.bubbles().V0[i]) / a.bubbles().V0[i]);
    EXPECT_LT(worst, 0.02);
}

// A hidden bubble does not cost a second geometry a sub-step: the carried
// geometry calls it hidden until the next one, which sees whether the
// measured pass's growth opened its cell.  It comes back, to within the
// cluster's volume errors, rather than lingering or overshooting.
TEST(BubbleFoam, HiddenBubbleCarriedAndBackWithOneGeometryASubstep)
{
    const FlatLiquid liquid = FlatLiquid::still(0);
    const std::unique_ptr<BubbleFoam> foam = settledLooseCluster(liquid);
    BubbleFoam& a = *foam;
    // Nested near the centre of the bubble nearest the cluster's centre:
    // its neighbours all round cut off the far side of the radical plane,
    // where its cell would be.
    const Bubbles& b = a.bubbles();
    Vec3 centre = Vec3::Zero();
    for (const Vec3& x : b.x) centre += x / Scalar(b.size());
    std::size_t host = 0;
    for (std::size_t i = 1; i < b.size(); ++i)
        if ((b.x[i] - centre).norm() < (b.x[host] - centre).norm()) host = i;
    const BubbleId id = a.inject(b.x[host] + Vec3(0.5, 0, 0) * b.r[host], Vec3::Zero(), 0.4 * b.r[host]);
    Topology t;
    makePowerDiagramGeometry(false)->compute(a.bubbles(), true, false, t);
    ASSERT_EQ(t.hidden.size(), 1u) << "the nested bubble is not hidden";
    int substeps = 0, geometries = 0, hiddenAdvances = 0;
    for (int s = 0; s < 40; ++s)
    {
        const StepStats st = a.advance(&liquid, nullptr, 0.005);
        ASSERT_EQ(st.lone, 0u);
        substeps += st.substeps;
        geometries += st.geometries;
        hiddenAdvances += st.hidden > 0;
    }
    ASSERT_GT(hiddenAdvances, 0) << "the bubble showed at once: nothing carried while hidden";
    ASSERT_GE(substeps, 40);
    // One more for the injection, which invalidates the carried geometry.
    EXPECT_EQ(geometries, substeps + 1);
    makePowerDiagramGeometry(false)->compute(a.bubbles(), true, false, t);
    EXPECT_TRUE(t.hidden.empty());
    const auto at = std::find(a.bubbles().id.begin(), a.bubbles().id.end(), id) - a.bubbles().id.begin();
    ASSERT_LT(std::size_t(at), a.bubbles().size()) << "the nested bubble is gone";
    const Scalar V0 = a.bubbles().V0[std::size_t(at)];
    EXPECT_LT(std::abs(t.volumes[std::size_t(at)] - V0) / V0, 0.05);
}

// The parallel broadcast restores every replica, the master too, from the
// master's state after each advance (frothState.C, syncReplicas): with the
// measured radii, a foam restored after every advance steps as the one
// never restored does.
TEST(BubbleFoam, ReplicaRestoredEveryAdvanceStepsAsTheSerialFoam)
{
    const Parameters p = twoPasses();
    const FlatLiquid liquid = FlatLiquid::still(0);
    BubbleFoam serial(p), replica(p);
    looseCluster(serial);
    looseCluster(replica);
    int carried = 0;
    for (int s = 0; s < 20; ++s)
    {
        serial.advance(&liquid, nullptr, 0.01);
        replica.advance(&liquid, nullptr, 0.01);
        const BubbleFoam::State st = replica.state();
        carried += !st.measuredRadii.empty();
        replica.restore(st);
    }
    EXPECT_GT(carried, 10);
    ASSERT_EQ(serial.bubbles().id, replica.bubbles().id);
    Scalar off = 0;
    for (std::size_t i = 0; i < serial.bubbles().size(); ++i)
        off = std::max(off, (serial.bubbles().x[i] - replica.bubbles().x[i]).norm());
    // Round-off of rebuilt against kept triangulations, as in
    // RestartRemeasuresTheCarriedGeometry.
    EXPECT_LT(off, 1e-7);
}

TEST(BubbleFoam, RestartReproducesTheRun) { restartReproducesTheRun(1); }
TEST(BubbleFoam, RestartReproducesTheRunWithTwoVolumePasses) { restartReproducesTheRun(2); }

// Bubbles risen into a corner of a closed box rest against three walls; the
// normals of the walls they met are part of the state, so that a foam
// restored from state() (a restart, the parallel broadcast every advance)
// takes the same next step as the one never restored.  Without them the
// corner bubbles would lose two of their constraints for a sub-step.
TEST(BubbleFoam, StateKeepsTheWallNormalsOfACorner)
{
    Parameters p = quiet();
    p.maxStep = 0.005;
    // A current into the corner's two side walls, buoyancy into its top.
    const FlatLiquid liquid = FlatLiquid::uniform(0.05, Vec3(0.05, 0.05, 0));
    const BoxContainer box(Vec3(0, 0, 0), Vec3(0.01, 0.01, 0.01));
    BubbleFoam a(p);
    std::mt19937 rng(3);
    std::uniform_real_distribution<Scalar> U(0, 1);
    for (int k = 0; k < 40; ++k)
        a.inject(Vec3(0.0075, 0.0075, 0.0075) + 0.0025 * Vec3(U(rng), U(rng), U(rng)), Vec3::Zero(),
                 5e-4 * (0.8 + 0.4 * U(rng)));
    // Until a bubble rests against two walls (they come and go as the
    // cluster settles).
    auto corners = [](const BubbleFoam::State& st) {
        int c = 0;
        for (const WallNormals& w : st.wallNormals) c += w.count >= 2;
        return c;
    };
    for (int s = 0; s < 200 && corners(a.state()) == 0; ++s) a.advance(&liquid, &box, 0.005);
    const BubbleFoam::State mid = a.state();
    ASSERT_EQ(mid.wallNormals.size(), mid.bubbles.size());
    const int corner = corners(mid);
    ASSERT_GT(corner, 0) << "no bubble rests against two walls";

    BubbleFoam b(p), c(p);
    b.restore(mid);
    BubbleFoam::State dropped = mid;
    dropped.wallNormals.clear();
    c.restore(dropped);
    a.advance(&liquid, &box, 0.005);
    b.advance(&liquid, &box, 0.005);
    c.advance(&liquid, &box, 0.005);
    ASSERT_EQ(a.bubbles().id, b.bubbles().id);
    Scalar moved = 0, droppedMoved = 0;
    for (std::size_t i = 0; i < a.bubbles().size(); ++i)
    {
        moved = std::max(moved, (a.bubbles().x[i] - b.bubbles().x[i]).norm());
        droppedMoved = std::max(droppedMoved, (a.bubbles().x[i] - c.bubbles().x[i]).norm());
    }
    // To round-off (the restored foam rebuilds its triangulation and
    // samples the fields again; its film areas, which the film shear
    // reads, differ in the last bits): 1e-11 radii.
    EXPECT_LE(moved, 5e-15) << "restored with its wall normals";
    EXPECT_GT(droppedMoved, 1e-9) << "the test does not depend on the normals";

    BubbleFoam::State bad = mid;
    bad.wallNormals.pop_back();
    EXPECT_THROW(b.restore(bad), InvalidInput);
    bad = mid;
    bad.wallNormals[0].count = 1;
    bad.wallNormals[0].n[0] = Vec3(2, 0, 0);
    EXPECT_THROW(b.restore(bad), InvalidInput);
}

// A foam large enough to be kept in spatial order (froth/SpatialOrder.h):
// injected in random order it is re-sorted, and must move as the same foam
// injected already sorted (bubble by bubble, to round-off: only summation
// orders differ).  A field left out of the permutation moves bubbles by a
// good fraction of their radius in these steps.
TEST(BubbleFoam, SpatialOrderKeepsTheFoam)
{
    Parameters p = Parameters::fromPhysics();
    p.burstRate = 0;
    const int n = 9000;
    const RandomFoam rf = makeRandomFoam(n, 3, 12.0, 0.58, 0.3, 1e-4);
    std::vector<Vec3> x(n);
    for (int i = 0; i < n; ++i) x[i] = Vec3(rf.x[i], rf.y[i], rf.z[i]);
    const std::vector<std::int32_t> order = spatialOrder(x);
    ASSERT_FALSE(isIdentity(order));
    const FlatLiquid liquid = FlatLiquid::still(0.5 * rf.side);
    const BoxContainer box(Vec3::Constant(-0.01 * rf.side), Vec3::Constant(1.01 * rf.side), true);

    // Stirred: random velocities of a few radii per sub-step.
    std::mt19937 rng(4);
    std::normal_distribution<Scalar> N(0, 0.05);
    std::vector<Vec3> v(n);
    for (Vec3& vi : v) vi = Vec3(N(rng), N(rng), N(rng));
    BubbleFoam a(p), b(p);
    std::vector<Vec3> xs(n), vs(n);
    std::vector<Scalar> rs(n);
    for (int k = 0; k < n; ++k)
    {
        xs[k] = x[order[k]];
        vs[k] = v[order[k]];
        rs[k] = rf.r[order[k]];
    }
    a.inject(x, v, rf.r); // id i: generated bubble i
    b.inject(xs, vs, rs); // id k: generated bubble order[k]
    a.advance(&liquid, &box, 1e-3);
    b.advance(&liquid, &box, 1e-3);
    const std::vector<BubbleId> firstOrder = a.bubbles().id;
    // Past the second sort (every 32 sub-steps), when velocities, their last
    // change and ages are no longer zero.
    while (a.stepCount() < 40)
    {
        a.advance(&liquid, &box, 1e-3);
        b.advance(&liquid, &box, 1e-3);
    }
    ASSERT_EQ(a.stepCount(), b.stepCount());
    EXPECT_NE(a.bubbles().id, firstOrder) << "the second sort moved no bubble";
    // a was re-sorted: its ids are no longer in injection order.
    EXPECT_FALSE(std::is_sorted(a.bubbles().id.begin(), a.bubbles().id.end()));
    ASSERT_EQ(a.bubbles().size(), std::size_t(n));
    ASSERT_TRUE(a.balanced());
    Scalar moved = 0, worst = 0;
    for (int k = 0; k < n; ++k)
    {
        const std::ptrdiff_t ia = a.indexOf(order[k]), ib = b.indexOf(k);
        ASSERT_GE(ia, 0);
        ASSERT_GE(ib, 0);
        const Scalar r = b.bubbles().r[ib];
        moved = std::max(moved, (b.bubbles().x[ib] - xs[k]).norm() / r);
        worst = std::max(worst, (a.bubbles().x[ia] - b.bubbles().x[ib]).norm() / r);
        // Radii follow the volumes, and so the centres, to the same order
        // (a triangulation repaired by flips visits its cells in another
        // order than a fresh one: round-off).
        EXPECT_NEAR(a.bubbles().r[ia], r, 1e-6 * r);
        EXPECT_NEAR(a.bubbles().V0[ia], b.bubbles().V0[ib], 1e-9 * b.bubbles().V0[ib]);
    }
    EXPECT_GT(moved, 1e-2); // the foam did move
    EXPECT_LT(worst, 1e-6) << "largest difference, in radii";
}

TEST(BubbleFoam, NoCentreCrossesAWallEvenAtHighSpeed)
{
    Parameters p = quiet();
    p.maxStep = 0.02;
    BubbleFoam foam(p);
    const BoxContainer box(Vec3(0, 0, 0), Vec3(0.01, 0.01, 0.01));
    std::mt19937 rng(9);
    std::uniform_real_distribution<Scalar> U(-1, 1);
    // 5-20 m/s in a 1 cm box: many radii per step without sub-stepping.
    for (int k = 0; k < 30; ++k)
        foam.inject(Vec3(0.005, 0.005, 0.005) + 0.004 * Vec3(U(rng), U(rng), U(rng)), 12.0 * Vec3(U(rng), U(rng), U(rng)), 3e-4);
    // Started overlapping the wall and outside it: projected in.
    foam.inject(Vec3(-0.001, 0.005, 0.005), Vec3(-5, 0, 0), 5e-4);
    foam.inject(Vec3(0.0102, 0.0102, 0.0102), Vec3(10, 10, 10), 5e-4);
    for (int s = 0; s < 10; ++s)
    {
        foam.advance(nullptr, &box, 0.02);
        for (const Vec3& x : foam.bubbles().x)
        {
            Scalar psi; Vec3 g;
            box.psi(x, psi, g);
            ASSERT_GE(psi, 0) << "step " << s;
        }
    }
}

namespace {
// A box container whose walls are not solids, with a sphere obstacle that
// is (a 2D slab's faces around a solid, say).
struct BoxAroundObstacle : SolidField
{
    BoxContainer box{Vec3(0, 0, 0), Vec3(0.01, 0.01, 0.01)};
    SphereObstacle obstacle{Vec3(0.005, 0.005, 0.002), 0.001};
    mutable std::size_t solidQueries = 0;
    void sample(std::size_t n, const Vec3* x, Hint*, Scalar* psi, Vec3* g) const override
    {
        solidQueries += n;
        for (std::size_t k = 0; k < n; ++k) obstacle.psi(x[k], psi[k], g[k]);
    }
    bool containerIsSolid() const override { return false; }
    void sampleContainer(std::size_t n, const Vec3* x, Hint*, Scalar* d, Vec3* g) const override
    {
        for (std::size_t k = 0; k < n; ++k)
        {
            Scalar a, b; Vec3 ga, gb;
            box.psi(x[k], a, ga);
            obstacle.psi(x[k], b, gb);
            d[k] = std::min(a, b);
            g[k] = a < b ? ga : gb;
        }
    }
};
}

TEST(BubbleFoam, ContainerWallsAreNotSolids)
{
    // Bubbles thrown at the box walls and at the obstacle: none crosses
    // either, only those that met the obstacle count as having touched a
    // solid, and solid adhesion pulls only toward the obstacle.
    Parameters p = quiet();
    p.gravity = p.buoyancy = false;
    p.solidAdhesion = 5;
    BubbleFoam foam(p);
    const BoxAroundObstacle solids;
    foam.inject(Vec3(0.0005, 0.005, 0.005), Vec3(-2, 0, 0), 3e-4);   // at a box wall
    foam.inject(Vec3(0.005, 0.005, 0.0035), Vec3(0, 0, -2), 3e-4);   // above the obstacle
    for (int s = 0; s < 20; ++s)
    {
        foam.advance(nullptr, &solids, 0.005);
        for (const Vec3& x : foam.bubbles().x)
        {
            Scalar a, b; Vec3 g;
            solids.box.psi(x, a, g);
            solids.obstacle.psi(x, b, g);
            ASSERT_GE(a, 0) << "step " << s;
            ASSERT_GE(b, 0) << "step " << s;
        }
    }
    EXPECT_GT(solids.solidQueries, 0u);
    const Bubbles& b = foam.bubbles();
    ASSERT_EQ(b.size(), 2u);
    EXPECT_EQ(b.touchedSolid[0], 0) << "a container wall is not a solid";
    EXPECT_EQ(b.touchedSolid[1], 1);
    Scalar psi; Vec3 g;
    solids.obstacle.psi(b.x[1], psi, g);
    EXPECT_LT(psi, 2 * b.r[1]) << "adhesion holds it at the obstacle";
}

TEST(BubbleFoam, HiddenBubbleDoesNotBlowUp)
{
    Parameters p = quiet();
    p.gravity = false;
    BubbleFoam foam(p);
    foam.inject(Vec3(0, 0, 0), Vec3::Zero(), 2e-3);
    foam.inject(Vec3(1e-4, 0, 0), Vec3::Zero(), 2e-4); // inside the big one: no power cell
    foam.inject(Vec3(0, 0, 0), Vec3::Zero(), 2e-3);    // duplicate centre
    for (int s = 0; s < 50; ++s)
    {
        const StepStats st = foam.advance(nullptr, nullptr, 0.01);
        for (std::size_t i = 0; i < foam.bubbles().size(); ++i)
        {
            ASSERT_TRUE(foam.bubbles().x[i].allFinite());
            ASSERT_TRUE(std::isfinite(foam.bubbles().r[i]) && foam.bubbles().r[i] > 0);
        }
        ASSERT_TRUE(st.pcgConverged);
    }
    // The springs separated the duplicates.
    EXPECT_GT((foam.bubbles().x[0] - foam.bubbles().x[2]).norm(), 1e-3);
}

TEST(BubbleFoam, VortexCarriesBubbles)
{
    Parameters p = quiet();
    p.buoyancy = false; p.gravity = false;
    BubbleFoam foam(p);
    foam.inject(Vec3(0.01, 0, -0.05), Vec3::Zero(), 5e-4);
    const FlatLiquid vortex = FlatLiquid::vortex(0, Vec3::Zero(), Vec3(0, 0, 2));
    foam.advance(&vortex, nullptr, 1.0);
    // Drag drives the bubble along the liquid velocity omega x r; it lags by
    // the slip that provides the centripetal force (~1/3 of |u| here).
    const Vec3 x = foam.bubbles().x[0], v = foam.bubbles().v[0];
    const Vec3 u = Vec3(0, 0, 2).cross(x);
    EXPECT_GT(v.dot(u.normalized()), 0.6 * u.norm());
    EXPECT_LT((v - u).norm(), 0.5 * u.norm());
    const FlatLiquid flow = FlatLiquid::uniform(0, Vec3(0.1, 0, 0));
    BubbleFoam f2(p);
    f2.inject(Vec3(0, 0, -0.05), Vec3::Zero(), 5e-4);
    f2.advance(&flow, nullptr, 1.0);
    // Steady: drag c r^2 (U - v)^2 balances the (absolute) damping c_vis v.
    const Scalar c = p.dragFactor() * 25e-8, U = 0.1, cv = p.viscousDamping;
    // c (U - v)^2 = cv v  ->  v = U + cv/(2c) - sqrt((U + cv/(2c))^2 - U^2)
    const Scalar B = U + cv / (2 * c), vs = B - std::sqrt(B * B - U * U);
    EXPECT_NEAR(f2.bubbles().v[0].x(), vs, 2e-3); // quadratic drag closes the rest like 1/t
}
