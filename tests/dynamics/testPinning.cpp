// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Contact-line pinning on solids (Pinning.cpp) and hanging bubbles
// (froth/Bursting.h): a bubble on a vertical wall stays below the pinning
// size and slides above it at the speed where drag takes the rest of its
// buoyancy; an air bubble that nothing holds up bursts at the hanging rate,
// counted.
#include <gtest/gtest.h>

#include <cmath>

#include "froth/AnalyticFields.h"
#include "froth/BubbleFoam.h"
#include "froth/Bursting.h"
#include "froth/DragLaws.h"
#include "froth/Forces.h"

using namespace froth;

namespace {


/// The coke preset without bursting: a glass wall at x = 0, liquid up to z = 0.05.
Parameters glass()
{
    Parameters p = Parameters::preset("coke");
    p.burstRate = 0;
    return p;
}

/// The pinning radius with the centre on the wall (w = 2 r):
/// k sigma 2 r dcos = lift(r).
Scalar pinningRadius(const Parameters& p)
{
    const Scalar lift3 = (p.rhoLiquid - p.rhoGas) * p.g.norm() * 4.0 / 3.0 * pi;
    return std::sqrt(p.pinningFactor * p.surfaceTension * 2 * p.pinningHysteresis / lift3);
}

struct WallRun
{
    Vec3 x0, x, v;
    Scalar psi;
};

WallRun onTheWall(const Parameters& p, Scalar r, Scalar T)
{
    const BoxContainer box(Vec3(0, -0.05, -0.05), Vec3(0.1, 0.05, 0.1), true);
    const FlatLiquid liquid = FlatLiquid::still(0.08);
    BubbleFoam foam(p);
    // Nucleated on the glass: the ball half a radius into it.
    foam.inject(Vec3(0.5 * r, 0, 0), Vec3::Zero(), r);
    WallRun run{foam.bubbles().x[0], {}, {}, 0};
    foam.advance(&liquid, &box, T);
    run.x = foam.bubbles().x[0];
    run.v = foam.bubbles().v[0];
    run.psi = run.x.x();
    return run;
}

} // namespace

TEST(Pinning, SlidingBubbleTravelsAtItsVelocityWhateverTheStep)
{
    // A bubble above the pinning radius slides up the glass just off it: at
    // steps of 5 ms and of a frame it covers what its velocity says, but
    // for the first step's lag (implicit Euler starts it at rest).
    Parameters fine = glass(), coarse = glass();
    fine.maxStep = 0.005;
    coarse.maxStep = 1.0 / 30;
    const Scalar r = 1.5 * pinningRadius(fine), T = 0.5;
    const WallRun a = onTheWall(fine, r, T), b = onTheWall(coarse, r, T);
    const Scalar v = a.v.z();
    EXPECT_NEAR(b.v.z(), v, 0.01 * v);
    EXPECT_GT(b.x.z() - b.x0.z(), v * (T - 2 * coarse.maxStep)) << b.x.transpose();
    EXPECT_NEAR(b.x.z(), a.x.z(), 1.5 * v * coarse.maxStep);
    EXPECT_LT(b.x.x(), 0.5 * r); // along the wall
}

TEST(Pinning, ForceOfTheContactWidth)
{
    Parameters p;
    p.pinningHysteresis = 0.1; p.surfaceTension = 0.07;
    const Scalar r = 1e-3, k = p.pinningFactor;
    EXPECT_NEAR(k, 24 / (pi * pi * pi), 1e-15);
    EXPECT_NEAR(pinningForce(p, r, -0.2e-3), k * 0.07 * 2 * r * 0.1, 1e-18); // centre in the wall: w = 2 r
    EXPECT_NEAR(pinningForce(p, r, 0.6e-3), k * 0.07 * 2 * 0.8e-3 * 0.1, 1e-18);
    EXPECT_EQ(pinningForce(p, r, r), 0);
    EXPECT_EQ(pinningForce(p, r, INFINITY), 0);
    EXPECT_EQ(pinningForce(p, r, NAN), 0);
    p.pinningHysteresis = 0;
    EXPECT_EQ(pinningForce(p, r, 0), 0);
}

TEST(Pinning, SticksBelowAndSlidesAbove)
{
    // Kernel level: tangential force below F_pin sticks (creep law, implicit),
    // above it a sliding bubble feels F_pin against its motion.
    Parameters p;
    p.pinningHysteresis = 0.1;
    const Scalar r = 0.5e-3, F = pinningForce(p, r, 0);
    Bubbles b;
    b.push(0, Vec3::Zero(), Vec3(0, 0, 0), r, 4.0 / 3.0 * pi * r * r * r, -1);
    BubbleSamples s;
    s.hasSolid = true;
    s.psi = {0}; s.gradPsi = {Vec3::UnitX()}; s.submerged = {1};
    const Topology t;
    ForceAccumulator out;
    out.reset(1, 0);
    addPinning({b, t, s, p, b.V0, 0.01}, out);
    EXPECT_EQ(out.f[0], Vec3::Zero()); // at rest: no force, a stiff implicit slope
    EXPECT_NEAR(out.dfdv[0](2, 2), -F / p.pinningCreep, 1e-12 * F / p.pinningCreep);
    EXPECT_EQ(out.dfdv[0](0, 0), 0); // normal: not its business
    b.v[0] = Vec3(0.3, 0, 0.05);     // sliding up at 5 cm/s (and leaving the wall)
    out.reset(1, 0);
    out.f[0] = Vec3(0, 0, 10 * F);   // pushed on, hard
    addPinning({b, t, s, p, b.V0, 0.01}, out);
    EXPECT_NEAR(out.f[0].z(), 9 * F, 1e-12 * F);
    EXPECT_NEAR(out.dfdv[0](2, 2), 0, 1e-12 * F);
    EXPECT_NEAR(out.dfdv[0](1, 1), -F / 0.05, 1e-9 * F);
}

TEST(Pinning, SmallBubbleStaysOnAVerticalWallLargeOneSlides)
{
    const Parameters p = glass();
    const Scalar rc = pinningRadius(p);
    // coke on a drinking glass: about 0.50 mm (doc/parameters.md)
    EXPECT_GT(rc, 0.45e-3);
    EXPECT_LT(rc, 0.55e-3);
    // Below the pinning radius: it stays, creeping at most at v_s.
    const Scalar small = 0.7 * rc;
    const WallRun a = onTheWall(p, small, 2.0);
    EXPECT_LT(std::abs(a.x.z() - a.x0.z()), 2.0 * p.pinningCreep + 1e-9) << a.x.transpose();
    EXPECT_LT(a.psi, 0.5 * small);  // on the wall
    // Without pinning the same bubble slides up the wall at about its rise velocity.
    Parameters q = p;
    q.pinningHysteresis = 0;
    const WallRun loose = onTheWall(q, small, 0.5);
    EXPECT_GT(loose.v.z(), 0.8 * terminalVelocity(q, small));
    // Above it: it slides, at the speed where drag takes what the pinning
    // leaves of its lift.
    const Scalar large = 1.5 * rc;
    // (Half a second: it is still below the surface, 8 cm up.)
    const Scalar T = 0.5;
    const WallRun c = onTheWall(p, large, T);
    const Scalar V = 4.0 / 3.0 * pi * large * large * large;
    const Scalar rest = (p.rhoLiquid * V - gravitationalMass(p, V, 1)) * p.g.norm() - pinningForce(p, large, c.psi);
    Scalar lo = 0, hi = 1;
    for (int k = 0; k < 200; ++k)
    {
        const Scalar m = 0.5 * (lo + hi);
        ((dragRate(p, large, m).rate + p.viscousDamping) * m < rest ? lo : hi) = m;
    }
    EXPECT_NEAR(c.v.z(), lo, 0.01 * lo);
    EXPECT_LT(c.v.z(), 0.9 * terminalVelocity(p, large));
    // It gets there within a few steps, and covers nearly that distance.
    EXPECT_GT(c.x.z() - c.x0.z(), 0.8 * lo * T);
    EXPECT_LT(c.psi, 0.5 * large); // along the wall
    std::printf("pinning radius %.3f mm; r = %.3f mm moved %.2e m in 2 s; r = %.3f mm slides at %.4f m/s "
                "(expected %.4f, free rise %.4f)\n",
                rc * 1e3, small * 1e3, std::abs(a.x.z() - a.x0.z()), large * 1e3, c.v.z(), lo,
                terminalVelocity(p, large));
}

TEST(Hanging, WhatHoldsABubbleUp)
{
    // 0 surface; 1 air, in contact with 0; 2 air, alone; 3 air, on a wall.
    Parameters p;
    p.pinningHysteresis = 0.1;
    Bubbles b;
    const Scalar r = 1e-3, V = 4.0 / 3.0 * pi * r * r * r;
    for (int k = 0; k < 4; ++k) b.push(k, Vec3(3 * r * k, 0, 0), Vec3::Zero(), r, V, -1);
    b.cls = {BubbleClass::surface, BubbleClass::air, BubbleClass::air, BubbleClass::air};
    Topology t;
    t.contacts = {{0, 1}};
    BubbleSamples s;
    s.psi = {INFINITY, INFINITY, INFINITY, 0.2e-3};
    s.gradPsi.assign(4, Vec3::UnitX());
    EXPECT_EQ(hangingBubbles(b, t, s, p), (std::vector<std::uint8_t>{0, 0, 1, 0}));
    // Touching a wall that does not hold it (no pinning, no adhesion): hanging.
    p.pinningHysteresis = 0;
    EXPECT_EQ(hangingBubbles(b, t, s, p), (std::vector<std::uint8_t>{0, 0, 1, 1}));
    p.solidAdhesion = 0.4;
    b.touchedSolid[3] = 1;
    EXPECT_EQ(hangingBubbles(b, t, s, p), (std::vector<std::uint8_t>{0, 0, 1, 0}));
    // A chain: 2 held through 1 and 0.
    t.contacts.push_back({1, 2});
    EXPECT_EQ(hangingBubbles(b, t, s, p), (std::vector<std::uint8_t>{0, 0, 0, 0}));
    // Without samples of a solid (none configured) nothing is on a wall.
    s.psi.clear(); s.gradPsi.clear();
    EXPECT_EQ(hangingBubbles(b, t, s, p)[3], 1);
}

TEST(Hanging, AirBubblesThatNothingHoldsBurstCounted)
{
    for (const bool lone : {true, false})
    {
        Parameters p = Parameters::preset("pouringWater");
        p.burstRate = 0;   // only the hanging rate
        p.gravity = false; // they would fall back into the liquid
        p.hangingTime = 0.1;
        p.loneBubbles = lone;
        BubbleFoam foam(p);
        const int n = 400;
        for (int k = 0; k < n; ++k) foam.inject(Vec3(0.01 * (k % 20), 0.01 * (k / 20), 0.05), Vec3::Zero(), 1.5e-3);
        const FlatLiquid liquid = FlatLiquid::still(0);
        foam.advance(&liquid, nullptr, p.hangingTime);
        const double alive = double(foam.bubbles().size()) / n;
        EXPECT_NEAR(alive, std::exp(-1.0), 0.08) << (lone ? "lone" : "together");
        EXPECT_TRUE(foam.balanced());
        EXPECT_EQ(foam.counters().burst + foam.bubbles().size(), std::uint64_t(n));
        foam.advance(&liquid, nullptr, 15 * p.hangingTime);
        EXPECT_EQ(foam.bubbles().size(), 0u);
        EXPECT_EQ(foam.counters().burst, std::uint64_t(n));
        EXPECT_TRUE(foam.balanced());
    }
}

TEST(Hanging, FoamOnTheLiquidAndBubblesOnAWallStay)
{
    // A raft floating on the liquid with a second layer on it, and a bubble
    // stuck to a wall in the air: nothing hangs, nothing bursts.
    Parameters p = Parameters::preset("coke");
    p.burstRate = 0;
    p.hangingTime = 0.01;
    const Scalar r = 0.4e-3;
    BubbleFoam foam(p);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) foam.inject(Vec3(0.01 + 1.8 * r * i, 1.8 * r * j, 0), Vec3::Zero(), r);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) foam.inject(Vec3(0.01 + 1.8 * r * (i + 0.5), 1.8 * r * (j + 0.5), 1.5 * r), Vec3::Zero(), r);
    foam.inject(Vec3(0.5 * r, 0, 0.005), Vec3::Zero(), r); // on the wall x = 0, above the liquid
    const BoxContainer box(Vec3(0, -0.05, -0.05), Vec3(0.1, 0.05, 0.1), true);
    const FlatLiquid liquid = FlatLiquid::still(0);
    foam.advance(&liquid, &box, 0.5);
    EXPECT_EQ(foam.bubbles().size(), 26u);
    EXPECT_EQ(foam.counters().burst, 0u);
}
