// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// The explicit baseline integrator (Parameters::integrator =
// symplecticEuler): terminal velocity, first order, sub-stepping to its
// stability limit, and the error when that limit is below minStep.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "froth/AnalyticFields.h"
#include "froth/BubbleFoam.h"

using namespace froth;

namespace {


/// One bubble in still liquid under buoyancy, gravity and quadratic drag.
Parameters dragOnly(Integrator integrator)
{
    Parameters p = Parameters::fromPhysics();
    p.stiffness = 0; p.weakAttraction = 0; p.liquidAdhesion = 0; p.solidAdhesion = 0; p.solidAttraction = 0;
    p.viscousDamping = 0; p.laplacianDamping = 0; p.volumeCorrection = 0; p.burstRate = 0; p.measureVolumes = false;
    p.dragCoefficient = 0.5;
    p.maxDisplacement = INFINITY;
    p.integrator = integrator;
    return p;
}

struct Terminal
{
    Scalar vt, tau;
};

Terminal terminal(const Parameters& p, Scalar r)
{
    const Scalar V = 4.0 / 3.0 * pi * r * r * r, c = p.dragFactor() * r * r;
    const Scalar vt = std::sqrt((p.rhoLiquid - p.rhoGas) * V * p.g.norm() / c);
    return {vt, inertialMass(p, V, 1.0) / (c * vt)};
}

} // namespace

TEST(Integrator, SymplecticEulerReachesTerminalVelocity)
{
    const Scalar r = 1e-3;
    Parameters p = dragOnly(Integrator::symplecticEuler);
    p.maxStep = 0.02;
    const Terminal t = terminal(p, r);
    // h = 0.02 s is above the explicit limit (about 0.7 tau, tau ~ 12 ms):
    // the step must be sub-stepped, not blow up.
    ASSERT_GT(0.02, 0.9 * t.tau);
    const FlatLiquid liquid = FlatLiquid::still(10.0);
    BubbleFoam foam(p);
    foam.inject(Vec3(0, 0, 0), Vec3::Zero(), r);
    int substeps = 0;
    for (int k = 0; k < 50; ++k) substeps += foam.advance(&liquid, nullptr, 0.02).substeps;
    EXPECT_GT(substeps, 50);
    EXPECT_NEAR(foam.bubbles().v[0].z(), t.vt, 1e-9 * t.vt);
    EXPECT_EQ(foam.bubbles().v[0].x(), 0);
}

TEST(Integrator, SymplecticEulerIsFirstOrder)
{
    const Scalar r = 1e-3;
    Parameters p = dragOnly(Integrator::symplecticEuler);
    const Terminal t = terminal(p, r);
    const Scalar T = 2 * t.tau, exact = t.vt * std::tanh(2.0);
    const FlatLiquid liquid = FlatLiquid::still(10.0);
    std::vector<double> e;
    for (int N : {20, 40, 80, 160})
    {
        p.maxStep = T / N;
        BubbleFoam foam(p);
        foam.inject(Vec3(0, 0, 0), Vec3::Zero(), r);
        int substeps = 0;
        for (int k = 0; k < N; ++k) substeps += foam.advance(&liquid, nullptr, T / N).substeps;
        EXPECT_EQ(substeps, N); // within the limit: no sub-stepping
        e.push_back(std::abs(foam.bubbles().v[0].z() - exact));
    }
    for (std::size_t k = 1; k < e.size(); ++k) EXPECT_NEAR(std::log2(e[k - 1] / e[k]), 1.0, 0.1);
}

TEST(Integrator, ExplicitAndImplicitAgreeAtSmallSteps)
{
    const Scalar r = 1e-3;
    const FlatLiquid liquid = FlatLiquid::still(10.0);
    Scalar v[2];
    int k = 0;
    for (Integrator i : {Integrator::implicitEuler, Integrator::symplecticEuler})
    {
        Parameters p = dragOnly(i);
        p.maxStep = 1e-4;
        BubbleFoam foam(p);
        foam.inject(Vec3(0, 0, 0), Vec3::Zero(), r);
        foam.advance(&liquid, nullptr, 0.01);
        v[k++] = foam.bubbles().v[0].z();
    }
    EXPECT_NEAR(v[0], v[1], 1e-2 * std::abs(v[0]));
}

TEST(Integrator, StiffClusterStaysBounded)
{
    // k = 8 N/m, 0.3 mm bubbles, h = 2.5 ms: h^2 k / m ~ 1e3, far beyond the
    // explicit limit; sub-stepping keeps it finite and at rest-scale speeds.
    Parameters p = Parameters::fromPhysics();
    p.burstRate = 0;
    p.stiffness = 8;
    p.integrator = Integrator::symplecticEuler;
    const int n = 30;
    const Scalar r = 0.3e-3, L = r * 2.2 * std::cbrt(double(n));
    const BoxContainer box(Vec3(0, 0, -L), Vec3(L, L, L), true);
    const FlatLiquid liquid = FlatLiquid::still(0);
    std::mt19937 rng(7);
    std::uniform_real_distribution<Scalar> U(0, 1);
    std::vector<Vec3> x(n);
    for (auto& q : x) q = Vec3(U(rng) * L, U(rng) * L, (U(rng) - 1) * L);
    BubbleFoam foam(p);
    foam.inject(x, std::vector<Vec3>(n, Vec3::Zero()), std::vector<Scalar>(n, r));
    int substeps = 0;
    for (int s = 0; s < 2; ++s)
    {
        const StepStats st = foam.advance(&liquid, &box, 0.0025);
        substeps += st.substeps;
        ASSERT_TRUE(std::isfinite(st.kineticEnergy));
        ASSERT_LT(st.maxSpeed, 1.0);
    }
    std::printf("stiff cluster: %d sub-steps for 2 steps of 2.5 ms\n", substeps);
    EXPECT_GT(substeps, 20);
    for (std::size_t i = 0; i < foam.bubbles().size(); ++i) ASSERT_TRUE(foam.bubbles().x[i].allFinite());
}

TEST(Integrator, ExplicitLimitBelowMinStepIsAnError)
{
    Parameters p = Parameters::fromPhysics();
    p.burstRate = 0;
    p.stiffness = 8;
    p.integrator = Integrator::symplecticEuler;
    p.minStep = 1e-3; // the pair's limit is ~1e-5 s
    BubbleFoam foam(p);
    foam.inject(Vec3(0, 0, 0), Vec3::Zero(), 0.3e-3);
    foam.inject(Vec3(0.4e-3, 0, 0), Vec3::Zero(), 0.3e-3);
    try
    {
        foam.advance(nullptr, nullptr, 0.01);
        FAIL() << "no error";
    }
    catch (const std::runtime_error& e)
    {
        EXPECT_NE(std::string(e.what()).find("symplecticEuler"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("minStep"), std::string::npos) << e.what();
    }
}

TEST(Integrator, SafetyIsValidated)
{
    Parameters p = Parameters::fromPhysics();
    for (Scalar s : {0.0, -1.0, 1.5, double(NAN)})
    {
        p.explicitSafety = s;
        EXPECT_THROW(p.validate(), InvalidInput) << s;
    }
    p.explicitSafety = 1;
    EXPECT_NO_THROW(p.validate());
}
