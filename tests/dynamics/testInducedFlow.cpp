// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// The flow a moving bubble induces in the liquid (froth/InducedFlow.h):
// the dipole of a sphere in potential flow, its fade, its scaling, the grid
// against all pairs, and a small bubble carried round a large rising one.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>

#include "froth/AnalyticFields.h"
#include "froth/BallGeometry.h"
#include "froth/BubbleFoam.h"
#include "froth/InducedFlow.h"

using namespace froth;

namespace {

void add(Bubbles& b, const Vec3& x, const Vec3& v, Scalar r)
{
    b.push(BubbleId(b.size()), x, v, r, 4.0 / 3.0 * pi * r * r * r, -1);
}

// Batchelor's dipole, faded, from every other bubble, over the weights' sum
// where that passes one: the reference.
Vec3 dipoleSum(const Bubbles& b, std::size_t i, Scalar strength)
{
    Vec3 u = Vec3::Zero();
    Scalar weight = 0;
    for (std::size_t j = 0; j < b.size(); ++j)
    {
        if (j == i) continue;
        const Vec3 d = b.x[i] - b.x[j], w = strength * b.v[j];
        const Scalar R = b.r[j], s = d.norm() / R;
        if (s >= inducedFlowReachEnd) continue;
        const Scalar t = std::clamp((s - inducedFlowReachStart) / (inducedFlowReachEnd - inducedFlowReachStart), 0.0, 1.0);
        const Scalar a = 1 / std::max<Scalar>(s, 1), fade = 1 - t * t * (3 - 2 * t);
        const Vec3 e = d.normalized();
        u += 0.5 * a * a * a * fade * (3 * w.dot(e) * e - w);
        weight += a * a * a * fade;
    }
    return u / std::max<Scalar>(1, weight);
}

} // namespace

TEST(InducedFlow, IsTheDipoleOfASphere)
{
    const Scalar R = 1e-3, w = 0.1;
    Bubbles b;
    add(b, Vec3::Zero(), Vec3(0, 0, w), R);
    add(b, Vec3(0, 0, 2 * R), Vec3::Zero(), 1e-5);     // ahead: pushed on at w/8
    add(b, Vec3(2 * R, 0, 0), Vec3::Zero(), 1e-5);     // beside: back at w/16
    add(b, Vec3(0, 0, -3.5 * R), Vec3::Zero(), 1e-5);  // behind, half faded
    add(b, Vec3(4.01 * R, 0, 0), Vec3::Zero(), 1e-5);  // out of reach
    add(b, Vec3(0, 0.5 * R, 0), Vec3::Zero(), 1e-5);   // inside: the surface's value
    std::vector<Vec3> flow;
    inducedFlow(b, {}, {}, 1, flow);
    EXPECT_NEAR((flow[1] - Vec3(0, 0, w / 8)).norm(), 0, 1e-15);
    EXPECT_NEAR((flow[2] - Vec3(0, 0, -w / 16)).norm(), 0, 1e-15);
    EXPECT_NEAR((flow[3] - Vec3(0, 0, 0.5 * w / (3.5 * 3.5 * 3.5))).norm(), 0, 1e-15);
    EXPECT_EQ(flow[4], Vec3::Zero());
    EXPECT_NEAR((flow[5] - Vec3(0, 0, -w / 2)).norm(), 0, 1e-15);
    EXPECT_EQ(flow[0], Vec3::Zero()); // the others are at rest
}

TEST(InducedFlow, ScalesWithStrengthSlipAndDepth)
{
    const Scalar R = 1e-3;
    Bubbles b;
    add(b, Vec3(0, 0, -0.01), Vec3(0, 0, 0.1), R);
    add(b, Vec3(0, 0, -0.01 + 2 * R), Vec3::Zero(), 1e-5);
    std::vector<Vec3> full, half, moving, air;
    inducedFlow(b, {}, {}, 1, full);
    inducedFlow(b, {}, {}, 0.5, half);
    EXPECT_NEAR((half[1] - 0.5 * full[1]).norm(), 0, 1e-15);
    // A liquid moving with the bubble: no slip, no dipole.
    inducedFlow(b, {}, {Vec3(0, 0, 0.1), Vec3(0, 0, 0.1)}, 1, moving);
    EXPECT_EQ(moving[1], Vec3::Zero());
    // At the surface (phi > -r): none; 1.5 r deep, half.
    inducedFlow(b, {-0.9 * R, -0.9 * R}, {}, 1, air);
    EXPECT_EQ(air[1], Vec3::Zero());
    std::vector<Vec3> shallow;
    inducedFlow(b, {-1.5 * R, -1.5 * R}, {}, 1, shallow);
    EXPECT_NEAR((shallow[1] - 0.5 * full[1]).norm(), 0, 1e-15);
    inducedFlow(b, {}, {}, 0, air);
    EXPECT_EQ(air[1], Vec3::Zero());
}

TEST(InducedFlow, NoFlowOutrunsItsFastestSource)
{
    // Fifty bubbles at one point, all moving: their dipoles superposed would
    // be fifty times as fast.
    Bubbles b;
    for (int k = 0; k < 50; ++k) add(b, Vec3(1e-5 * k, 0, 0), Vec3(0, 0, 0.1), 1e-3);
    std::vector<Vec3> flow;
    inducedFlow(b, {}, {}, 1, flow);
    for (const Vec3& u : flow) EXPECT_LE(u.norm(), 0.1 * (1 + 1e-12));
}

TEST(InducedFlow, GridAgreesWithAllPairs)
{
    // Radii over a factor of 20 in a 2 cm box, and one bubble a metre off
    // (the grid coarsens rather than span it).
    std::mt19937 rng(7);
    std::uniform_real_distribution<Scalar> U(0, 1);
    Bubbles b;
    for (int k = 0; k < 3000; ++k)
        add(b, Vec3(U(rng), U(rng), U(rng)) * 0.02, Vec3(U(rng) - 0.5, U(rng) - 0.5, U(rng)) * 0.2,
            7.5e-5 * std::pow(20.0, U(rng)));
    add(b, Vec3(1, 0, 0), Vec3(0, 0, 0.2), 1e-3);
    std::vector<Vec3> flow;
    inducedFlow(b, {}, {}, 1, flow);
    Scalar worst = 0, largest = 0;
    std::size_t reached = 0;
    for (std::size_t i = 0; i < b.size(); ++i)
    {
        const Vec3 ref = dipoleSum(b, i, 1);
        worst = std::max(worst, (flow[i] - ref).norm());
        largest = std::max(largest, ref.norm());
        reached += ref.norm() > 0;
    }
    EXPECT_GT(reached, 1000u);
    EXPECT_LT(worst, 1e-12 * largest);
}

// A 75 µm bubble 0.7 R off the path of a 1.4 mm one rising at its terminal
// velocity in a still liquid.  Without the flow the large one runs into it;
// with it the small one is carried round and left behind (a tracer on that streamline of the
// potential flow stays 0.47 R off the sphere at the equator, where a 75 µm
// ball reaches 0.054 R).
TEST(InducedFlow, CarriesASmallBubbleRoundALargeOne)
{
    auto closest = [](Scalar strength) {
        Parameters p = Parameters::preset("coke");
        p.burstRate = 0;
        p.inducedFlow = strength;
        const Scalar R = 1.4e-3, r = 7.5e-5, vt = terminalVelocity(p, R);
        BubbleFoam foam(p);
        foam.inject(Vec3(0, 0, -0.05), Vec3(0, 0, vt), R);
        foam.inject(Vec3(0.7 * R, 0, -0.05 + 3 * R), Vec3(0, 0, terminalVelocity(p, r)), r);
        const FlatLiquid liquid = FlatLiquid::still(0);
        Scalar gap = 1;
        for (int k = 0; k < 60; ++k)
        {
            foam.advance(&liquid, nullptr, 1e-3);
            const Bubbles& b = foam.bubbles();
            gap = std::min(gap, (b.x[1] - b.x[0]).norm() - b.r[0] - b.r[1]);
        }
        const bool passed = foam.bubbles().x[0].z() > foam.bubbles().x[1].z() + R;
        return std::make_pair(gap, passed);
    };
    // Without the flow it is pushed ahead, touching; with it, left behind.
    const auto [ploughed, ahead] = closest(0);
    EXPECT_LT(ploughed, 0);
    EXPECT_FALSE(ahead);
    const auto [carried, behind] = closest(1);
    EXPECT_GT(carried, 0);
    EXPECT_TRUE(behind);
}
