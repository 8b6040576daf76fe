// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Force models of method.md §4 against their formulas, Jacobians against
// finite differences, continuity across class changes.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "froth/AnalyticFields.h"
#include "froth/BesselK1.h"
#include "froth/Classification.h"
#include "froth/Forces.h"

using namespace froth;

namespace {

struct Scene
{
    Bubbles b;
    Topology t;
    BubbleSamples s;
    Parameters p;
    ForceAccumulator out;

    Scene() { p.stiffness = 0; p.liquidAdhesion = 0; p.dragCoefficient = 0; p.buoyancy = false; p.gravity = false; }
    void add(const Vec3& x, Scalar r, const Vec3& v = Vec3::Zero())
    {
        b.push(b.size(), x, v, r, 4.0 / 3.0 * pi * r * r * r, -1);
    }
    void fields(Scalar level = 1e9) // flat surface at z = level, still liquid
    {
        const std::size_t n = b.size();
        s.hasLiquid = true;
        s.phi.resize(n); s.gradPhi.assign(n, Vec3::UnitZ()); s.u.assign(n, Vec3::Zero());
        s.psi.assign(n, INFINITY); s.gradPsi.assign(n, Vec3::Zero());
        s.submerged.resize(n); s.surfaceWeight.resize(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            s.phi[i] = b.x[i].z() - level;
            s.submerged[i] = submergedFraction(s.phi[i], b.r[i]);
            s.surfaceWeight[i] = surfaceWindow(s.phi[i], b.r[i]);
        }
    }
    void run()
    {
        ForceInput in{b, t, s, p, b.V0};
        computeForces(in, out);
    }
};

} // namespace

TEST(Forces, RestLengthLimits)
{
    // lambda = 0: the 120-degree double bubble, l^2 = ri^2 + rj^2 - ri rj.
    EXPECT_NEAR(restLength(1, 1, 0), 1.0, 1e-15);
    EXPECT_NEAR(restLength(1, 2, 0), std::sqrt(3.0), 1e-15);
    // lambda = 1: spheres that just touch.
    EXPECT_NEAR(restLength(1, 2, 1), 3.0, 1e-15);
}

TEST(Forces, StrongInteractionFormulaAndJacobian)
{
    Scene sc;
    sc.p.stiffness = 4;
    sc.p.wetness = 0.4;
    sc.add(Vec3(0, 0, 0), 1e-3);
    sc.add(Vec3(1.5e-3, 0.3e-3, -0.2e-3), 0.8e-3);
    sc.t.contacts = {{0, 1}};
    sc.fields();
    sc.run();
    const Vec3 d = sc.b.x[0] - sc.b.x[1];
    const Scalar l = restLength(1e-3, 0.8e-3, 0.4);
    const Vec3 f0 = -4 * (d.norm() - l) * d.normalized();
    EXPECT_LT((sc.out.f[0] - f0).norm(), 1e-12 * f0.norm());
    EXPECT_LT((sc.out.f[1] + f0).norm(), 1e-12 * f0.norm());
    // Stretched spring (|d| > l): the full Jacobian, check by central differences.
    ASSERT_GT(d.norm(), l);
    Mat3 J;
    for (int a = 0; a < 3; ++a)
    {
        Scene p = sc, m = sc;
        const Scalar e = 1e-9;
        p.b.x[0][a] += e; m.b.x[0][a] -= e;
        p.run(); m.run();
        J.col(a) = (p.out.f[0] - m.out.f[0]) / (2 * e);
    }
    EXPECT_LT((J - sc.out.dfdx[0]).norm(), 1e-5 * J.norm());
    EXPECT_LT((sc.out.dfdxEdge[0] + sc.out.dfdx[0]).norm(), 1e-12 * J.norm());
}

TEST(Forces, WetnessVariesWithHeightAboveTheSurface)
{
    Parameters p;
    p.wetness = 0.6;
    p.dryWetness = 0.1;
    EXPECT_EQ(p.wetnessAt(0.05), 0.6);          // drainageHeight 0: constant
    EXPECT_FALSE(p.drainage());
    p.drainageHeight = 0.02;
    EXPECT_TRUE(p.drainage());
    EXPECT_EQ(p.wetnessAt(-0.01), 0.6);         // in the liquid: wet
    EXPECT_EQ(p.wetnessAt(0.0), 0.6);           // at the surface
    EXPECT_NEAR(p.wetnessAt(0.01), 0.35, 1e-15); // half way: linear
    EXPECT_EQ(p.wetnessAt(0.02), 0.1);          // drained
    EXPECT_EQ(p.wetnessAt(1.0), 0.1);
    EXPECT_EQ(p.wetnessAt(INFINITY), 0.1);      // no liquid at all
    EXPECT_EQ(p.wetnessAt(NAN), 0.6);           // never NaN
    EXPECT_NO_THROW(p.validate());
    Parameters bad = p;
    bad.dryWetness = 1.5;
    try { bad.validate(); FAIL(); }
    catch (const InvalidInput& e) { EXPECT_NE(std::string(e.what()).find("dryWetness"), std::string::npos); }
    bad = p;
    bad.drainageHeight = -1;
    EXPECT_THROW(bad.validate(), InvalidInput);
    bad.drainageHeight = NAN;
    EXPECT_THROW(bad.validate(), InvalidInput);
}

TEST(Forces, DrainageRestLengthIsThePairMeanAndTheJacobianIsConsistent)
{
    // Two bubbles above the surface at different heights: l_ij uses the mean
    // of their wetnesses; the assembled Jacobian is the exact derivative of
    // the force with the wetness of the step held (phi sampled at the start),
    // and the neglected part (the wetness following phi) is the predicted
    // O(r / H) rank-one term.
    Scene sc;
    sc.p.stiffness = 4;
    sc.p.wetness = 0.6;
    sc.p.dryWetness = 0.1;
    sc.p.drainageHeight = 0.01;
    const Scalar ri = 1e-3, rj = 0.8e-3;
    sc.add(Vec3(0, 0, 2e-3), ri);
    sc.add(Vec3(1.5e-3, 0.3e-3, 4.5e-3), rj);
    sc.t.contacts = {{0, 1}};
    sc.fields(0);
    sc.run();
    const Scalar li = sc.p.wetnessAt(2e-3), lj = sc.p.wetnessAt(4.5e-3);
    EXPECT_NEAR(li, 0.5, 1e-15);
    EXPECT_NEAR(lj, 0.375, 1e-15);
    const Vec3 d = sc.b.x[0] - sc.b.x[1];
    const Scalar l = restLength(ri, rj, 0.5 * (li + lj));
    const Vec3 f0 = -4 * (d.norm() - l) * d.normalized();
    EXPECT_LT((sc.out.f[0] - f0).norm(), 1e-12 * f0.norm());
    EXPECT_LT((sc.out.f[1] + f0).norm(), 1e-12 * f0.norm());
    ASSERT_GT(d.norm(), l); // stretched: the full spring Jacobian applies
    Mat3 Jheld, Jfull;
    for (int a = 0; a < 3; ++a)
    {
        const Scalar e = 1e-9;
        Scene p = sc, m = sc;
        p.b.x[0][a] += e; m.b.x[0][a] -= e;
        p.run(); m.run();             // samples held
        Jheld.col(a) = (p.out.f[0] - m.out.f[0]) / (2 * e);
        p.fields(0); m.fields(0);     // phi follows the bubble
        p.run(); m.run();
        Jfull.col(a) = (p.out.f[0] - m.out.f[0]) / (2 * e);
    }
    EXPECT_LT((Jheld - sc.out.dfdx[0]).norm(), 1e-5 * Jheld.norm());
    EXPECT_LT((sc.out.dfdxEdge[0] + sc.out.dfdx[0]).norm(), 1e-12 * Jheld.norm());
    // Neglected: k n (dl/dlambda_i) (dlambda_i/dphi) grad(phi)^T, with
    // dl/dlambda_i = 3 ri rj / (4 l) (mean of two) and grad(phi) = z.
    const Scalar dldphi = 3 * ri * rj / (4 * l) * (0.1 - 0.6) / 0.01;
    const Mat3 neglected = 4 * d.normalized() * dldphi * Vec3::UnitZ().transpose();
    EXPECT_LT((Jfull - Jheld - neglected).norm(), 1e-4 * neglected.norm());
    EXPECT_LT(neglected.norm(), 0.1 * Jheld.norm()); // small next to the spring term
    // Symmetric blocks: the solve's matrix stays SPD.
    EXPECT_LT((sc.out.dfdx[0] - sc.out.dfdx[0].transpose()).norm(), 1e-12 * Jheld.norm());
}

TEST(Forces, ConstantWetnessIsUnchangedByTheDrainageKeywords)
{
    // drainageHeight = 0 (the default), or a dry wetness equal to the wet
    // one: bit-identical forces whatever phi is.
    Scene a;
    a.p.stiffness = 4;
    a.p.wetness = 0.4;
    a.add(Vec3(0, 0, 3e-3), 1e-3);
    a.add(Vec3(1.2e-3, 0.9e-3, 5e-3), 0.7e-3);
    a.t.contacts = {{0, 1}};
    a.fields(0);
    a.run();
    Scene b = a;
    b.p.dryWetness = 0.1; // without drainageHeight: ignored
    b.run();
    Scene c = a;
    c.p.drainageHeight = 0.01; c.p.dryWetness = 0.4;
    c.run();
    for (int k = 0; k < 2; ++k)
    {
        EXPECT_EQ(a.out.f[k], b.out.f[k]);
        EXPECT_EQ(a.out.f[k], c.out.f[k]);
        EXPECT_EQ(a.out.dfdx[k], b.out.dfdx[k]);
    }
}

TEST(Forces, CompressedSpringJacobianIsNegativeSemidefinite)
{
    Scene sc;
    sc.p.stiffness = 8;
    sc.add(Vec3(0, 0, 0), 1e-3);
    sc.add(Vec3(0.5e-3, 0.2e-3, 0), 1e-3);
    sc.t.contacts = {{0, 1}};
    sc.fields();
    sc.run();
    Eigen::SelfAdjointEigenSolver<Mat3> es(sc.out.dfdx[0]);
    EXPECT_LE(es.eigenvalues().maxCoeff(), 1e-12);
}

TEST(Forces, CoincidentCentresGetAFiniteDeterministicForce)
{
    Scene sc;
    sc.p.stiffness = 4;
    sc.add(Vec3(0, 0, 0), 1e-3);
    sc.add(Vec3(0, 0, 0), 1e-3);
    sc.t.contacts = {{0, 1}};
    sc.fields();
    sc.run();
    EXPECT_TRUE(sc.out.f[0].allFinite());
    EXPECT_GT(sc.out.f[0].norm(), 0);
    EXPECT_TRUE(sc.out.dfdx[0].allFinite());
}

TEST(Forces, DragFormulaAndJacobian)
{
    Scene sc;
    sc.p.dragCoefficient = 0.5;
    sc.add(Vec3(0, 0, 0), 1e-3, Vec3(0.1, -0.05, 0.2));
    sc.fields();
    sc.s.hasVelocity = true;
    sc.s.u[0] = Vec3(0.02, 0.01, 0);
    sc.run();
    const Vec3 w = sc.s.u[0] - sc.b.v[0];
    const Scalar c = pi / 2 * 0.5 * sc.p.rhoLiquid * 1e-6;
    EXPECT_LT((sc.out.f[0] - c * w.norm() * w).norm(), 1e-12 * sc.out.f[0].norm());
    Mat3 J;
    for (int a = 0; a < 3; ++a)
    {
        Scene p = sc, m = sc;
        const Scalar e = 1e-7;
        p.b.v[0][a] += e; m.b.v[0][a] -= e;
        p.run(); m.run();
        J.col(a) = (p.out.f[0] - m.out.f[0]) / (2 * e);
    }
    EXPECT_LT((J - sc.out.dfdv[0]).norm(), 1e-6 * J.norm());
}

TEST(Forces, BuoyancyAndDragAreContinuousAcrossTheSurface)
{
    // Sweep a bubble through the surface: the submerged fraction and so
    // buoyancy and drag change by O(step) between neighbouring positions.
    const Scalar r = 1e-3;
    Scalar last = submergedFraction(-2 * r, r);
    EXPECT_EQ(last, 1.0);
    for (Scalar phi = -2 * r; phi <= 2 * r; phi += 1e-3 * r)
    {
        const Scalar s = submergedFraction(phi, r);
        EXPECT_LE(std::abs(s - last), 2e-3);
        last = s;
    }
    EXPECT_EQ(last, 0.0);
    EXPECT_NEAR(submergedFraction(0, r), 0.5, 1e-15);
    // Surface window vanishes where the class changes (|phi| = r).
    EXPECT_NEAR(surfaceWindow(r * (1 - 1e-9), r), 0, 1e-15);
    EXPECT_NEAR(surfaceWindow(0, r), 1, 1e-15);
}

TEST(Forces, BuoyancyLiftsAndGravityPulls)
{
    Scene sc;
    sc.p.buoyancy = true;
    sc.p.gravity = true;
    sc.add(Vec3(0, 0, -0.1), 1e-3);
    sc.fields(0);
    sc.run();
    const Scalar V = sc.b.V0[0];
    EXPECT_NEAR(sc.out.f[0].z(), (sc.p.rhoLiquid - sc.p.rhoGas) * V * 9.81, 1e-12);
}

TEST(Forces, LiquidAdhesionPullsTowardsTheSurface)
{
    Scene sc;
    sc.p.liquidAdhesion = 0.45;
    sc.add(Vec3(0, 0, 0.3e-3), 1e-3);
    sc.fields(0);
    sc.run();
    const Scalar w = surfaceWindow(0.3e-3, 1e-3);
    EXPECT_NEAR(sc.out.f[0].z(), -0.45 * w * 0.3e-3, 1e-15);
    EXPECT_NEAR(sc.out.dfdx[0](2, 2), -0.45 * w, 1e-12);
}

TEST(Forces, WeakInteractionAttractsSurfaceNeighbours)
{
    Scene sc;
    sc.p.weakAttraction = 1e-5;
    sc.add(Vec3(0, 0, 0), 1e-3);
    sc.add(Vec3(4e-3, 0, 0), 0.5e-3);
    sc.t.weakNeighbours = {{0, 1}};
    sc.fields(0);
    sc.run();
    // The flotation law: alpha (s_i V_i)(s_j V_j) / (V_ref/2)^2 K1(d/l_c) / K1(2 r_ref/l_c),
    // equal and opposite.
    const Scalar lc = sc.p.capillaryLength, rr = sc.p.referenceRadius;
    auto V = [&](Scalar r) { return 4.0 / 3.0 * pi * r * r * r; };
    const Scalar s0 = sc.s.submerged[0], s1 = sc.s.submerged[1];
    const Scalar F = 1e-5 * (s0 * V(1e-3)) * (s1 * V(0.5e-3)) / std::pow(V(rr) / 2, 2) * std::cyl_bessel_k(1.0, 4e-3 / lc) /
                     std::cyl_bessel_k(1.0, 2 * rr / lc) * sc.s.surfaceWeight[0] * sc.s.surfaceWeight[1];
    EXPECT_GT(F, 0);
    // Within the K1 approximation's error (froth/BesselK1.h), twice.
    EXPECT_NEAR(sc.out.f[0].x(), F, 6e-7 * F);
    EXPECT_NEAR(sc.out.f[1].x(), -F, 6e-7 * F);
    EXPECT_EQ((sc.out.f[0] + sc.out.f[1]).norm(), 0.0);
    // Not surface bubbles: nothing.
    Scene deep = sc;
    deep.fields(1.0);
    deep.run();
    EXPECT_EQ(deep.out.f[0].norm(), 0.0);
}

TEST(Forces, SolidForces)
{
    Scene sc;
    sc.p.solidAdhesion = 0.3;
    sc.p.solidAttraction = 1e-8;
    sc.p.solidAttractionRange = 5e-3;
    sc.add(Vec3(0, 0, 0), 1e-3);
    sc.add(Vec3(1, 0, 0), 1e-3);
    sc.fields(0);
    sc.s.hasSolid = true;
    sc.s.psi = {0.5e-3, 0.5e-3};
    sc.s.gradPsi = {Vec3::UnitX(), Vec3::UnitX()};
    sc.b.touchedSolid = {1, 0};
    sc.run();
    const Scalar att = 1e-8 / std::sqrt(0.25e-6 + 1e-6) * (1 - 0.1) * (1 - 0.1);
    const Scalar w = solidWindow(0.5e-3, 1e-3); // the ball half a radius into the wall
    EXPECT_NEAR(w, (1 - 0.25) * (1 - 0.25), 1e-15);
    EXPECT_NEAR(sc.out.f[0].x(), -0.3 * w * 0.5e-3 - att, 1e-15);
    EXPECT_NEAR(sc.out.f[1].x(), -att, 1e-15);   // never touched: attraction only
    EXPECT_NEAR(sc.out.dfdx[0](0, 0), -0.3 * w, 1e-15);
    // A ball that has left the wall (its centre a diameter off): no adhesion.
    sc.s.psi = {2e-3, 2e-3};
    sc.run();
    EXPECT_NEAR(sc.out.f[0].x(), sc.out.f[1].x(), 1e-18);
}

TEST(Forces, LaplacianDampingOfTheContactGraph)
{
    Scene sc;
    sc.p.laplacianDamping = 2;
    sc.add(Vec3(0, 0, 0), 1e-3, Vec3(1, 0, 0));
    sc.add(Vec3(1e-3, 0, 0), 1e-3, Vec3(1, 0, 0));
    sc.add(Vec3(2e-3, 0, 0), 1e-3, Vec3(1, 0, 0));
    sc.t.contacts = {{0, 1}, {1, 2}};
    sc.fields();
    sc.run();
    // (L v)_1 = v_1 - v_0/sqrt(2) - v_2/sqrt(2).
    EXPECT_NEAR(sc.out.f[1].x(), -2 * (1 - 2 / std::sqrt(2.0)), 1e-14);
    EXPECT_NEAR(sc.out.f[0].x(), -2 * (1 - 1 / std::sqrt(2.0)), 1e-14);
    EXPECT_NEAR(sc.out.dfdvEdge[0], 2 / std::sqrt(2.0), 1e-14);
}

TEST(Forces, UnconfiguredForcesAreNotEvaluated)
{
    Scene sc;
    sc.add(Vec3(0, 0, -0.1), 1e-3, Vec3(1, 2, 3));
    sc.fields(0);
    sc.run();
    EXPECT_EQ(sc.out.f[0].norm(), 0.0);
    EXPECT_EQ(sc.out.dfdv[0].norm(), 0.0);
}

TEST(Classification, SurfaceLiquidAirAndCovering)
{
    Bubbles b;
    const Scalar r = 1e-3;
    b.push(0, Vec3(0, 0, -3e-3), Vec3::Zero(), r, 1, -1);     // liquid
    b.push(1, Vec3(5e-3, 0, 0.2e-3), Vec3::Zero(), r, 1, -1); // surface
    b.push(2, Vec3(0, 0, 5e-3), Vec3::Zero(), r, 1, -1);      // air
    Topology t;
    Adjacency adj;
    adj.build(3, t, true);
    FlatLiquid liq = FlatLiquid::still(0);
    BubbleSamples s;
    s.phi.resize(3); s.gradPhi.resize(3);
    std::vector<Hint> h(3, -1);
    liq.sample(3, b.x.data(), h.data(), s.phi.data(), s.gradPhi.data(), nullptr);
    std::vector<BubbleClass> cls;
    std::vector<std::uint8_t> exposed;
    const auto dirs = sphereDirections(64);
    classify(b, adj, &liq, dirs, s, cls, exposed);
    EXPECT_EQ(cls[0], BubbleClass::liquid);
    EXPECT_EQ(cls[1], BubbleClass::surface);
    EXPECT_EQ(cls[2], BubbleClass::air);
    EXPECT_EQ(liq.sphereQueries, 64u); // only the candidate was sampled
    EXPECT_NEAR(s.surfaceWeight[1], surfaceWindow(0.2e-3, r), 1e-12);

    // Bubble e of the paper's Figure 3: within r of the surface, but its wet
    // part is covered by two bubbles below it: an air bubble.
    Bubbles c;
    c.push(0, Vec3(0, 0, 0.9e-3), Vec3::Zero(), r, 1, -1);
    c.push(1, Vec3(0, 0, -0.2e-3), Vec3::Zero(), 1.2e-3, 1, -1);
    Topology tc;
    tc.contacts = {{0, 1}};
    adj.build(2, tc, true);
    s.phi.resize(2); s.gradPhi.resize(2);
    liq.sample(2, c.x.data(), h.data(), s.phi.data(), s.gradPhi.data(), nullptr);
    classify(c, adj, &liq, dirs, s, cls, exposed);
    EXPECT_EQ(cls[0], BubbleClass::air);
    EXPECT_EQ(cls[1], BubbleClass::surface);
}

namespace {
// A drop of liquid: phi = |x - c| - R, negative inside; curved on the
// bubble's scale when R is a few radii.
struct DropLiquid : LiquidField
{
    Vec3 c = Vec3::Zero();
    Scalar R = 10e-3;
    mutable std::size_t sphereQueries = 0;
    void sample(std::size_t n, const Vec3* x, Hint*, Scalar* phi, Vec3* g, Vec3* u) const override
    {
        for (std::size_t i = 0; i < n; ++i)
        {
            phi[i] = (x[i] - c).norm() - R;
            g[i] = (x[i] - c).normalized();
            if (u) u[i] = Vec3::Zero();
        }
    }
    void samplePhi(std::size_t n, const Vec3* p, const Hint*, Scalar* phi) const override
    {
        sphereQueries += n;
        for (std::size_t i = 0; i < n; ++i) phi[i] = (p[i] - c).norm() - R;
    }
};
}

TEST(Classification, TangentPlaneMatchesFieldSamples)
{
    // Bubbles on a drop's surface, a raft of them in contact, so that
    // covering matters: the tangent plane must give the classes and surface
    // weights of the exact samples (to O(r/R) in the weights) and no queries.
    DropLiquid drop;
    const Scalar r = 1e-3;
    Bubbles b;
    int id = 0;
    for (Scalar h : {-0.9, -0.5, 0.0, 0.4, 0.8})
        for (int k = 0; k < 4; ++k)
        {
            const Scalar a = 0.5 * k + 0.3 * h;
            const Vec3 d(std::sin(a) * std::cos(2 * a), std::sin(a) * std::sin(2 * a), std::cos(a));
            b.push(id, drop.c + (drop.R + h * r) * d, Vec3::Zero(), r, 1, -1);
            ++id;
        }
    b.push(id++, drop.c + Vec3(0, 0, drop.R + 1.5 * r), Vec3::Zero(), r, 1, -1); // on top of one
    Topology t;
    for (std::size_t i = 0; i < b.size(); ++i)
        for (std::size_t j = i + 1; j < b.size(); ++j)
            if ((b.x[i] - b.x[j]).norm() < b.r[i] + b.r[j]) t.contacts.push_back({std::int32_t(i), std::int32_t(j)});
    ASSERT_FALSE(t.contacts.empty());
    Adjacency adj;
    adj.build(b.size(), t, true);
    BubbleSamples s;
    s.phi.resize(b.size()); s.gradPhi.resize(b.size());
    std::vector<Hint> h(b.size(), -1);
    drop.sample(b.size(), b.x.data(), h.data(), s.phi.data(), s.gradPhi.data(), nullptr);
    const auto dirs = sphereDirections(32);

    std::vector<BubbleClass> clsField, clsPlane;
    std::vector<std::uint8_t> exField, exPlane;
    classify(b, adj, &drop, dirs, s, clsField, exField, false);
    const std::vector<Scalar> wField = s.surfaceWeight;
    const std::size_t queries = drop.sphereQueries;
    EXPECT_GT(queries, 0u);
    classify(b, adj, &drop, dirs, s, clsPlane, exPlane, true);
    EXPECT_EQ(drop.sphereQueries, queries); // none more
    int surface = 0;
    for (std::size_t i = 0; i < b.size(); ++i)
    {
        EXPECT_EQ(clsPlane[i], clsField[i]) << "bubble " << i;
        EXPECT_NEAR(s.surfaceWeight[i], wField[i], 2 * r / drop.R) << "bubble " << i;
        surface += clsPlane[i] == BubbleClass::surface;
    }
    EXPECT_GT(surface, 4);
}

TEST(Forces, BesselK1MatchesTheLibraryWithinItsStatedError)
{
    // Abramowitz & Stegun's approximations against libstdc++'s series, from
    // touching floaters (1e-2 l_c) to far beyond any neighbour.
    Scalar worst = 0;
    for (Scalar x = 1e-2; x < 500; x *= 1.05)
    {
        const Scalar exact = std::cyl_bessel_k(1.0, x) * std::exp(x);
        worst = std::max(worst, std::abs(scaledBesselK1(x) / exact - 1));
    }
    EXPECT_LT(worst, 3e-7);
    // Far out, where K1 itself underflows, the ratio stays finite and 0 < it < 1.
    const Scalar far = besselK1Ratio(800, 0.7);
    EXPECT_TRUE(std::isfinite(far));
    EXPECT_GE(far, 0);
    EXPECT_LT(far, 1e-20);
    EXPECT_NEAR(besselK1Ratio(0.3, 0.3), 1, 1e-15);
}

TEST(Forces, FilmYieldHoldsUpToItsStressAndOnlyDissipates)
{
    // Two touching 3 mm soap bubbles, one sliding past the other at speeds
    // from far below the regularisation (a tenth of a radius a second) to
    // far above it: the friction grows to tau_y A and no further, opposes
    // the sliding and has no normal part.
    const Scalar r = 3e-3, sigma = 0.03, Y = 0.148;
    const Scalar A = pi * (r * r - 0.81 * r * r), Fy = Y * sigma / r * A, vc = 0.1 * r;
    for (const Scalar vt : {1e-6, 3e-4, 3e-3, 0.3})
    {
        Scene sc;
        sc.p.viscousDamping = 1e-300; // the damping model on, nothing else of it
        sc.p.filmYield = Y;
        sc.p.surfaceTension = sigma;
        sc.add(Vec3(0, 0, 0), r, Vec3(0, vt, 0));
        sc.add(Vec3(1.8 * r, 0, 0), r);
        sc.t.contacts = {{0, 1}};
        sc.fields();
        sc.run();
        EXPECT_NEAR(sc.out.f[0].y(), -Fy * vt / std::sqrt(vt * vt + vc * vc), 1e-12 * Fy) << vt;
        EXPECT_LE(std::abs(sc.out.f[0].y()), Fy);
        EXPECT_NEAR(sc.out.f[0].x(), 0, 1e-18);
        EXPECT_EQ(sc.out.f[1].y(), -sc.out.f[0].y());
    }
    EXPECT_GT(Parameters::preset("soap").filmYield, 0.14); // Princen and Kiss at 1 % liquid
    EXPECT_EQ(Parameters::fromPhysics().filmYield, 0);
}
