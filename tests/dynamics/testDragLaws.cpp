// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// The drag laws (froth/DragLaws.h): their limits against the analytic
// drag of a sphere, the Jacobian against finite differences, the terminal
// velocity against a single bubble's rise, and the presets' speeds.
#include <gtest/gtest.h>

#include <cmath>

#include "froth/AnalyticFields.h"
#include "froth/BubbleFoam.h"
#include "froth/DragLaws.h"
#include "froth/Forces.h"

using namespace froth;

namespace {


const DragLaw laws[] = {DragLaw::constant, DragLaw::schillerNaumann, DragLaw::meiKlausnerLawrence,
                        DragLaw::tomiyamaPure, DragLaw::tomiyamaContaminated};

/// Air in water, drag, buoyancy and gravity only.
Parameters water(DragLaw law)
{
    Parameters p = Parameters::fromPhysics();
    p.stiffness = 0; p.weakAttraction = 0; p.liquidAdhesion = 0; p.solidAdhesion = 0; p.solidAttraction = 0;
    p.laplacianDamping = 0; p.filmDamping = 0; p.volumeCorrection = 0; p.burstRate = 0;
    p.dragLaw = law;
    p.maxDisplacement = INFINITY;
    return p;
}

/// Buoyancy minus weight of a submerged bubble of radius r.
Scalar lift(const Parameters& p, Scalar r)
{
    const Scalar V = 4.0 / 3.0 * pi * r * r * r;
    return (p.rhoLiquid * V - gravitationalMass(p, V, 1)) * p.g.norm();
}

} // namespace

TEST(DragLaws, NamesRoundTrip)
{
    for (const DragLaw law : laws) EXPECT_EQ(dragLawFromName(toString(law)), law);
    EXPECT_EQ(dragLawNames().size(), sizeof(laws) / sizeof(laws[0]));
    try
    {
        dragLawFromName("stokes");
        FAIL();
    }
    catch (const InvalidInput& e)
    {
        EXPECT_EQ(e.parameter(), "dragLaw");
        EXPECT_NE(std::string(e.what()).find("schillerNaumann"), std::string::npos);
    }
}

TEST(DragLaws, CoefficientsAgainstTheirFormulas)
{
    Parameters p = water(DragLaw::schillerNaumann);
    const Scalar r = 0.5e-3, d = 2 * r;
    auto speed = [&](Scalar Re) { return Re * p.muLiquid / (p.rhoLiquid * d); };
    EXPECT_NEAR(dragCoefficientAt(p, r, speed(100)), 0.24 * (1 + 0.15 * std::pow(100.0, 0.687)), 1e-12);
    EXPECT_NEAR(dragCoefficientAt(p, r, speed(2000)), 0.44, 1e-12);
    p.dragLaw = DragLaw::meiKlausnerLawrence;
    // Hadamard–Rybczynski at small Re, Moore's 48/Re at large Re.
    EXPECT_NEAR(dragCoefficientAt(p, r, speed(1e-4)) * 1e-4, 16, 1e-2);
    EXPECT_NEAR(dragCoefficientAt(p, r, speed(1e6)) * 1e6, 48, 0.5);
    // Tomiyama: the deformed limit 8/3 Eo / (Eo + 4) for a large bubble.
    const Scalar R = 4e-3, Eo = (p.rhoLiquid - p.rhoGas) * p.g.norm() * 4 * R * R / p.surfaceTension;
    for (const DragLaw law : {DragLaw::tomiyamaPure, DragLaw::tomiyamaContaminated})
    {
        p.dragLaw = law;
        EXPECT_NEAR(dragCoefficientAt(p, R, 0.25), 8.0 / 3.0 * Eo / (Eo + 4), 1e-12) << toString(law);
    }
}

TEST(DragLaws, ForceGrowsWithSpeedAndSlopeIsItsLogDerivative)
{
    for (const DragLaw law : laws)
    {
        const Parameters p = water(law);
        for (const Scalar r : {0.05e-3, 0.3e-3, 1e-3, 4e-3})
        {
            Scalar last = 0;
            for (Scalar s = 1e-4; s < 2; s *= 1.3)
            {
                const DragRate a = dragRate(p, r, s);
                const Scalar f = a.rate * s;
                EXPECT_GT(f, last) << toString(law);
                last = f;
                EXPECT_GE(a.slope, 0);
                EXPECT_LE(a.slope, 1);
                // Away from a branch switch: d ln a / d ln s by central differences.
                const Scalar e = 1e-6, up = dragRate(p, r, s * (1 + e)).rate, dn = dragRate(p, r, s * (1 - e)).rate;
                const Scalar fd = std::log(up / dn) / std::log((1 + e) / (1 - e));
                if (std::abs(fd - a.slope) > 1e-4)
                {
                    // a kink (min/max of two branches) lies within the difference
                    const Scalar far = dragRate(p, r, s * 1.01).rate, near = dragRate(p, r, s * 0.99).rate;
                    EXPECT_TRUE(std::abs(std::log(far / a.rate) / std::log(1.01) - a.slope) < 1e-2 ||
                                std::abs(std::log(a.rate / near) / std::log(1 / 0.99) - a.slope) < 1e-2)
                        << toString(law) << " r " << r << " s " << s;
                }
            }
        }
    }
}

TEST(DragLaws, JacobianMatchesFiniteDifferences)
{
    for (const DragLaw law : {DragLaw::schillerNaumann, DragLaw::meiKlausnerLawrence, DragLaw::tomiyamaContaminated})
    {
        Parameters p = water(law);
        p.buoyancy = false; p.gravity = false; // no lift: the Jacobian is the tangent itself
        const Scalar r = 0.4e-3;
        Bubbles b;
        b.push(0, Vec3::Zero(), Vec3(0.01, -0.02, 0.05), r, 4.0 / 3.0 * pi * r * r * r, -1);
        BubbleSamples s;
        s.hasLiquid = s.hasVelocity = true;
        s.phi = {-1}; s.gradPhi = {Vec3::UnitZ()}; s.u = {Vec3(0.02, 0, -0.01)};
        s.submerged = {1}; s.surfaceWeight = {0};
        const Topology t;
        ForceAccumulator f0, f1;
        f0.reset(1, 0);
        addDrag({b, t, s, p, b.V0}, f0);
        Mat3 fd;
        for (int k = 0; k < 3; ++k)
        {
            Bubbles c = b;
            const Scalar e = 1e-7;
            c.v[0][k] += e;
            f1.reset(1, 0);
            addDrag({c, t, s, p, c.V0}, f1);
            fd.col(k) = (f1.f[0] - f0.f[0]) / e;
        }
        EXPECT_LT((fd - f0.dfdv[0]).norm(), 1e-5 * fd.norm()) << toString(law);
    }
}

TEST(DragLaws, TerminalVelocityBalancesTheLift)
{
    for (const DragLaw law : laws)
    {
        const Parameters p = water(law);
        for (const Scalar r : {0.02e-3, 0.2e-3, 0.5e-3, 1e-3, 3e-3, 8e-3})
        {
            const Scalar v = terminalVelocity(p, r);
            const Scalar f = (dragRate(p, r, v).rate + p.viscousDamping) * v;
            EXPECT_NEAR(f, lift(p, r), 1e-11 * lift(p, r)) << toString(law) << " r " << r;
        }
    }
    // Small bubbles: Stokes (rigid, 2/9 ...) and Hadamard–Rybczynski (clean, 1/3 ...).
    const Scalar r = 0.01e-3; // Re ~ 0.004
    Parameters p = water(DragLaw::schillerNaumann);
    p.viscousDamping = 0;
    const Scalar stokes = 2.0 / 9.0 * lift(p, r) / (4.0 / 3.0 * pi * r * r * r) * r * r / p.muLiquid;
    EXPECT_NEAR(terminalVelocity(p, r), stokes, 0.01 * stokes);
    p.dragLaw = DragLaw::meiKlausnerLawrence;
    EXPECT_NEAR(terminalVelocity(p, r), 1.5 * stokes, 0.02 * stokes);
}

TEST(DragLaws, SingleBubbleRisesAtTheLawsTerminalVelocity)
{
    // One bubble released at rest in still water: the implicit step's steady
    // state is the law's terminal velocity (the linearisation only damps the
    // approach).
    for (const DragLaw law : laws)
        for (const Scalar r : {0.2e-3, 0.6e-3, 2e-3})
        {
            const Parameters p = water(law);
            BubbleFoam foam(p);
            foam.inject(Vec3(0, 0, 0), Vec3::Zero(), r);
            const FlatLiquid deep = FlatLiquid::still(1e6);
            // Long enough to settle: 25 times the time the lift takes to
            // accelerate it to v_t (a clean 4 mm sphere rises at 4 m/s).
            const Scalar vt = terminalVelocity(p, r), V = 4.0 / 3.0 * pi * r * r * r;
            foam.advance(&deep, nullptr, std::max(1.0, 25 * inertialMass(p, V, 1) * vt / lift(p, r)));
            EXPECT_NEAR(foam.bubbles().v[0].z(), vt, 1e-6 * vt) << toString(law) << " r " << r;
            EXPECT_NEAR(foam.bubbles().v[0].x(), 0, 1e-12);
            // Never faster than v_t on the way (method.md §6, energy).
        }
}

TEST(DragLaws, NeverOvershootsTheTerminalVelocity)
{
    for (const DragLaw law : laws)
    {
        Parameters p = water(law);
        p.maxStep = 1.0 / 30;
        const Scalar r = 0.4e-3, vt = terminalVelocity(p, r);
        BubbleFoam foam(p);
        foam.inject(Vec3(0, 0, 0), Vec3::Zero(), r);
        const FlatLiquid deep = FlatLiquid::still(100);
        for (int k = 0; k < 30; ++k)
        {
            foam.advance(&deep, nullptr, 1.0 / 30);
            EXPECT_LE(foam.bubbles().v[0].z(), vt * (1 + 1e-9)) << toString(law);
        }
    }
}

TEST(DragLaws, PresetsRiseAsTheirLiquidsBubbles)
{
    // Contaminated water (Clift, Grace & Weber 1978): a 0.75 mm bubble rises
    // at about 8 cm/s, a 2 mm one at 15-20 cm/s; the constant C_D = 0.5 sent
    // the first up at 14 cm/s.  The coke and beer presets' small bubbles
    // rise at a few cm/s.
    const Parameters coke = Parameters::preset("coke");
    EXPECT_GT(terminalVelocity(coke, 0.375e-3), 0.05);
    EXPECT_LT(terminalVelocity(coke, 0.375e-3), 0.095);
    EXPECT_LT(terminalVelocity(coke, 0.2e-3), 0.05);
    const Parameters beer = Parameters::preset("beer");
    EXPECT_LT(terminalVelocity(beer, 0.3e-3), 0.07);
    // Clean water: the 2-3 mm bubbles' peak of 0.25 - 0.35 m/s.
    const Parameters water = Parameters::preset("pouringWater");
    EXPECT_GT(terminalVelocity(water, 1.5e-3), 0.2);
    EXPECT_LT(terminalVelocity(water, 1.5e-3), 0.35);
}
