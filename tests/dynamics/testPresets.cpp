// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Each scene preset produces its effect at realistic speeds.
#include <gtest/gtest.h>

#include "froth/AnalyticFields.h"
#include "froth/Bursting.h"
#include "froth/BubbleFoam.h"

using namespace froth;

TEST(Presets, BubblesRiseAtRealisticSpeeds)
{
    // A 1 mm air bubble rises at 0.1 - 0.3 m/s in every preset's liquid.
    for (const auto& name : Parameters::presetNames())
    {
        Parameters p = Parameters::preset(name);
        p.burstRate = 0;
        BubbleFoam foam(p);
        foam.inject(Vec3(0, 0, 0), Vec3::Zero(), 1e-3);
        const FlatLiquid deep = FlatLiquid::still(10);
        foam.advance(&deep, nullptr, 0.5);
        const Scalar v = foam.bubbles().v[0].z();
        EXPECT_GT(v, 0.1) << name;
        EXPECT_LT(v, 0.3) << name;
    }
}

TEST(Presets, CokeBubblesClusterOnTheSurface)
{
    // Two floating bubbles 4 radii apart, no contact: the weak interaction
    // pulls them together into contact within a few seconds.
    Parameters p = Parameters::preset("coke");
    p.burstRate = 0;
    const Scalar r = 0.4e-3;
    BubbleFoam foam(p);
    foam.inject(Vec3(0, 0, 0), Vec3::Zero(), r);
    foam.inject(Vec3(4 * r, 0, 0), Vec3::Zero(), r);
    const FlatLiquid liquid = FlatLiquid::still(0);
    const Scalar d0 = (foam.bubbles().x[0] - foam.bubbles().x[1]).norm();
    foam.advance(&liquid, nullptr, 3.0);
    const Scalar d1 = (foam.bubbles().x[0] - foam.bubbles().x[1]).norm();
    EXPECT_EQ(foam.bubbles().cls[0], BubbleClass::surface);
    EXPECT_LT(d1, 0.75 * d0);
    EXPECT_LT(d1, 2 * r); // in contact
}

TEST(Presets, SoapBubblesStickToWalls)
{
    // A bubble that touched the wall stays at it when pushed away gently.
    Parameters p = Parameters::preset("soap");
    p.burstRate = 0;
    const Scalar r = 3e-3;
    BubbleFoam foam(p);
    const BoxContainer box(Vec3(0, -1, -1), Vec3(1, 1, 1), true);
    foam.inject(Vec3(0.5 * r, 0, 0), Vec3(0.02, 0, 0), r);
    const FlatLiquid liquid = FlatLiquid::still(0);
    foam.advance(&liquid, &box, 2.0);
    EXPECT_TRUE(foam.bubbles().touchedSolid[0]);
    EXPECT_LT(foam.bubbles().x[0].x(), r); // still at the wall
    Parameters q = p;
    q.solidAdhesion = 0; q.solidAttraction = 0;
    BubbleFoam free(q);
    free.inject(Vec3(0.5 * r, 0, 0), Vec3(0.02, 0, 0), r);
    free.advance(&liquid, &box, 2.0);
    EXPECT_GT(free.bubbles().x[0].x(), foam.bubbles().x[0].x());
}

TEST(Presets, CokeBubblesStayOnTheGlassBottom)
{
    // Nucleated on the bottom of the glass (its ball meeting it): the solid
    // adhesion holds the bubble against its buoyancy; without it (the
    // plastic-beads comparison) it rises away.
    Parameters p = Parameters::preset("coke");
    p.burstRate = 0;
    const Scalar r = 0.4e-3;
    const BoxContainer glass(Vec3(-0.02, -0.02, 0), Vec3(0.02, 0.02, 0.1), true);
    const FlatLiquid liquid = FlatLiquid::still(0.08);
    BubbleFoam stuck(p);
    stuck.inject(Vec3(0, 0, 0.9 * r), Vec3::Zero(), r);
    stuck.advance(&liquid, &glass, 1.0);
    EXPECT_TRUE(stuck.bubbles().touchedSolid[0]);
    EXPECT_LT(stuck.bubbles().x[0].z(), 1.1 * r);
    Parameters q = p;
    q.solidAdhesion = 0;
    BubbleFoam bead(q);
    bead.inject(Vec3(0, 0, 0.9 * r), Vec3::Zero(), r);
    bead.advance(&liquid, &glass, 1.0);
    EXPECT_GT(bead.bubbles().x[0].z(), 0.02);
}

TEST(Presets, SoapFoamIsDrierAtTheTopAndLastsAtTheWalls)
{
    const Parameters p = Parameters::preset("soap");
    EXPECT_GT(p.wetnessAt(0), 0.4);
    EXPECT_LT(p.wetnessAt(0.05), 0.25);  // ten layers of 5 mm up
    const Scalar r = 3e-3;
    // Contact rest length of two equal bubbles: spheres that nearly touch
    // at the surface, a flat film high in the foam.
    EXPECT_GT(restLength(r, r, p.wetnessAt(0)) / (2 * r), 0.75);
    EXPECT_LT(restLength(r, r, p.wetnessAt(0.05)) / (2 * r), 0.65);
    EXPECT_LT(p.wallBurstFactor, 0.5);
    EXPECT_LT(hazardSurvival(p, r, 10.0), hazardSurvival(p, r, 10.0, p.wallBurstFactor));
}

TEST(Presets, SoapFoamPilesUp)
{
    // Bubbles released under a surface pile up: some end above it as air
    // bubbles resting on surface bubbles.
    Parameters p = Parameters::preset("soap");
    p.burstRate = 0;
    const Scalar r = 3e-3;
    BubbleFoam foam(p);
    std::vector<Vec3> x;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 4; ++k) x.push_back(Vec3(i * 2.1 * r, j * 2.1 * r, -0.03 - k * 2.1 * r));
    foam.inject(x, std::vector<Vec3>(x.size(), Vec3::Zero()), std::vector<Scalar>(x.size(), r));
    const BoxContainer box(Vec3(-r, -r, -0.1), Vec3(8 * r, 8 * r, 0.1), true);
    const FlatLiquid liquid = FlatLiquid::still(0);
    const StepStats st = foam.advance(&liquid, &box, 3.0);
    EXPECT_GT(st.air, 0u);
    EXPECT_GT(st.surface, 0u);
    Scalar top = -1;
    for (const Vec3& c : foam.bubbles().x) top = std::max(top, c.z());
    EXPECT_GT(top, 1.5 * r); // a second layer above the surface layer
}

TEST(Presets, PouringWaterBurstsQuicklyBeerLasts)
{
    auto burstFraction = [](const std::string& name, Scalar t) {
        Parameters p = Parameters::preset(name);
        BubbleFoam foam(p);
        for (int k = 0; k < 200; ++k) foam.inject(Vec3((k % 20) * 0.01, (k / 20) * 0.01, 0), Vec3::Zero(), 1.5e-3);
        const FlatLiquid liquid = FlatLiquid::still(0);
        foam.advance(&liquid, nullptr, t);
        return double(foam.counters().burst) / 200;
    };
    EXPECT_GT(burstFraction("pouringWater", 1.0), 0.7);
    EXPECT_LT(burstFraction("beer", 1.0), 0.05);
}

TEST(Presets, TallDrySoapPileKeepsItsVolumes)
{
    // A pile of 6 x 6 x 8 polydisperse soap bubbles resting on the surface
    // in a narrow box, its upper layers in the dry part (drainageHeight): the
    // volumes stay corrected and each bubble keeps a foam's number of
    // contacts (measured: 4.5 per bubble, mean volume error <= 6 %). With
    // lambda = 0.1 throughout the same pile's mean volume error swings to
    // 30-50 % (a taller one, the soapFoam tutorial's, collapses).
    auto pile = [](Scalar dry) {
        Parameters p = Parameters::preset("soap");
        p.burstRate = 0;
        p.wetness = std::max(p.wetness, dry);
        p.dryWetness = dry;
        BubbleFoam foam(p);
        std::vector<Vec3> x;
        std::vector<Scalar> r;
        const Scalar R = 3e-3;
        for (int k = 0; k < 8; ++k)
            for (int i = 0; i < 6; ++i)
                for (int j = 0; j < 6; ++j)
                {
                    x.push_back(Vec3((i + 0.5 + 0.2 * (k % 2)) * 2 * R, (j + 0.5) * 2 * R, k * 2 * R));
                    r.push_back(R * (0.7 + 0.6 * ((i * 7 + j * 3 + k * 5) % 10) / 10.0));
                }
        foam.inject(x, std::vector<Vec3>(x.size(), Vec3::Zero()), r);
        const BoxContainer box(Vec3(0, 0, -0.05), Vec3(12 * R, 12 * R, 0.2), true);
        const FlatLiquid liquid = FlatLiquid::still(0);
        StepStats st;
        for (int s = 0; s < 20; ++s) st = foam.advance(&liquid, &box, 0.05);
        return st;
    };
    const StepStats st = pile(0.2);
    EXPECT_LT(st.meanVolumeError, 0.1);
    EXPECT_LT(double(st.contacts) / st.alive, 10.0);
    EXPECT_GT(st.air, 150u); // still piled
}
