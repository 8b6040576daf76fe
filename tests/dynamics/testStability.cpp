// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Stability on hard cases (reduced size; FROTH_TEST_FULL=1 for full size).
// For each: no NaN or Inf, no centre outside a wall, PCG converged every
// step (a failed solve is retried smaller inside advance(); a step left
// unconverged at minStep fails the case), kinetic energy bounded, bookkeeping
// exact.  After the last test the program prints a table of the cases it ran
// (case, steps, max PCG iterations, max volume error, max speed, time): the
// whole suite in one run for doc/report/Allrun, a case's own rows under
// ctest, which runs each case on its own.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>

#include "froth/AnalyticFields.h"
#include "froth/BubbleFoam.h"

using namespace froth;

namespace {

const bool full = std::getenv("FROTH_TEST_FULL") && std::string(std::getenv("FROTH_TEST_FULL")) == "1";
int size(int reduced, int fullSize) { return full ? fullSize : reduced; }

struct Row
{
    std::string name;
    int steps = 0, pcgMax = 0, bubbles = 0;
    double volErr = 0, speed = 0, seconds = 0, keMax = 0, keBound = 0;
};
std::vector<Row> table;

// Energy that the scene can release: initial kinetic energy, buoyancy
// (or weight) over the height H, and the initial spring energy.
double energyBound(const BubbleFoam& foam, Scalar H)
{
    const auto& b = foam.bubbles();
    const Parameters& p = foam.parameters();
    double E = 0;
    for (std::size_t i = 0; i < b.size(); ++i)
    {
        E += 0.5 * inertialMass(p, b.V0[i], 1) * b.v[i].squaredNorm();
        E += (p.rhoLiquid + p.rhoGas) * b.V0[i] * p.g.norm() * H;
    }
    for (std::size_t i = 0; i < b.size(); ++i)
        for (std::size_t j = i + 1; j < b.size() && b.size() < 3000; ++j)
        {
            const Scalar d = (b.x[i] - b.x[j]).norm(), l = restLength(b.r[i], b.r[j], p.wetness);
            if (d < b.r[i] + b.r[j]) E += 0.5 * p.stiffness * (l - d) * (l - d);
        }
    return E + 1e-12;
}

void run(const std::string& name, BubbleFoam& foam, const LiquidField* liquid, const BoxContainer* box, int steps, Scalar h, Scalar H)
{
    Row row;
    row.name = name;
    row.bubbles = int(foam.bubbles().size());
    row.keBound = 2 * energyBound(foam, H);
    const auto t0 = std::chrono::steady_clock::now();
    for (int s = 0; s < steps; ++s)
    {
        StepStats st = foam.advance(liquid, box, h);
        row.steps += st.substeps;
        row.pcgMax = std::max(row.pcgMax, st.pcgMaxIterations);
        row.volErr = std::max(row.volErr, st.maxVolumeError);
        row.speed = std::max(row.speed, st.maxSpeed);
        row.keMax = std::max(row.keMax, st.kineticEnergy);
        ASSERT_TRUE(st.pcgConverged) << name << " step " << s;
        ASSERT_TRUE(foam.balanced()) << name << " step " << s;
        ASSERT_EQ(st.total.injected, st.alive + st.total.removed()) << name;
        ASSERT_TRUE(std::isfinite(st.kineticEnergy)) << name;
        ASSERT_LE(st.kineticEnergy, row.keBound) << name << " step " << s;
        const Bubbles& b = foam.bubbles();
        for (std::size_t i = 0; i < b.size(); ++i)
        {
            ASSERT_TRUE(b.x[i].allFinite() && b.v[i].allFinite()) << name << " bubble " << b.id[i];
            ASSERT_TRUE(std::isfinite(b.r[i]) && b.r[i] > 0) << name << " bubble " << b.id[i];
            if (box)
            {
                Scalar psi; Vec3 g;
                box->psi(b.x[i], psi, g);
                ASSERT_GE(psi, 0) << name << " bubble " << b.id[i] << " outside a wall at step " << s;
            }
        }
    }
    row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    table.push_back(row);
}

std::vector<Vec3> randomPoints(int n, const Vec3& lo, const Vec3& hi, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<Scalar> U(0, 1);
    std::vector<Vec3> x(n);
    for (auto& p : x) p = lo + (hi - lo).cwiseProduct(Vec3(U(rng), U(rng), U(rng)));
    return x;
}

Parameters scene()
{
    Parameters p = Parameters::fromPhysics();
    p.burstRate = 0.5;
    return p;
}

} // namespace

TEST(Stability, StiffSmallBubblesAtLargeStep)
{
    // k = 8 N/m with 0.15 mm bubbles at h = 0.02 s: h^2 k / m ~ 1e4.
    Parameters p = scene();
    p.stiffness = 8;
    p.maxStep = 0.02;
    BubbleFoam foam(p);
    const int n = size(200, 3000);
    const Scalar r = 0.15e-3, L = r * 2.2 * std::cbrt(double(n));
    const BoxContainer box(Vec3(0, 0, -L), Vec3(L, L, L), true);
    const FlatLiquid liquid = FlatLiquid::still(0);
    foam.inject(randomPoints(n, Vec3(0, 0, -L / 2), Vec3(L, L, L / 2), 1), std::vector<Vec3>(n, Vec3::Zero()), std::vector<Scalar>(n, r));
    run("stiff k=8 r=0.15mm h=0.02", foam, &liquid, &box, 20, 0.02, 2 * L);
}

TEST(Stability, RadiiSpread20x)
{
    BubbleFoam foam(scene());
    const int n = size(300, 3000);
    std::mt19937 rng(2);
    std::uniform_real_distribution<Scalar> U(0, 1);
    std::vector<Scalar> r(n);
    for (auto& x : r) x = 0.1e-3 * std::pow(20.0, U(rng)); // 0.1 - 2 mm
    const Scalar L = 1.2e-3 * std::cbrt(double(n)) * 1.5;
    const BoxContainer box(Vec3(0, 0, -L), Vec3(L, L, L), true);
    const FlatLiquid liquid = FlatLiquid::still(0);
    foam.inject(randomPoints(n, Vec3(0, 0, -L / 2), Vec3(L, L, L / 2), 3), std::vector<Vec3>(n, Vec3::Zero()), r);
    run("radii spread 20x", foam, &liquid, &box, 25, 0.02, 2 * L);
}

TEST(Stability, ManyBubblesInjectedAtOnePoint)
{
    BubbleFoam foam(scene());
    const int n = size(200, 1000);
    const BoxContainer box(Vec3(-0.02, -0.02, -0.02), Vec3(0.02, 0.02, 0.02), true);
    const FlatLiquid liquid = FlatLiquid::still(0.0);
    foam.inject(std::vector<Vec3>(n, Vec3(0, 0, -0.01)), std::vector<Vec3>(n, Vec3::Zero()), std::vector<Scalar>(n, 1e-3));
    run("1000 at one point (reduced 200)", foam, &liquid, &box, 25, 0.02, 0.04);
}

TEST(Stability, DuplicateCentres)
{
    BubbleFoam foam(scene());
    const int n = size(150, 1500);
    auto x = randomPoints(n, Vec3(0, 0, -0.01), Vec3(0.01, 0.01, 0), 4);
    std::vector<Vec3> xx;
    std::vector<Scalar> rr;
    for (const auto& p : x) { xx.push_back(p); xx.push_back(p); rr.push_back(8e-4); rr.push_back(8e-4); }
    const BoxContainer box(Vec3(-0.005, -0.005, -0.02), Vec3(0.015, 0.015, 0.01), true);
    const FlatLiquid liquid = FlatLiquid::still(0.0);
    foam.inject(xx, std::vector<Vec3>(xx.size(), Vec3::Zero()), rr);
    run("duplicate centres", foam, &liquid, &box, 25, 0.02, 0.03);
}

TEST(Stability, StartedOverlappingWallsAndCorners)
{
    BubbleFoam foam(scene());
    const Scalar L = 0.01;
    const BoxContainer box(Vec3(0, 0, 0), Vec3(L, L, L));
    std::vector<Vec3> x;
    // Every corner, edge midpoint and face centre, and just outside them.
    for (int i = 0; i <= 2; ++i)
        for (int j = 0; j <= 2; ++j)
            for (int k = 0; k <= 2; ++k)
            {
                const Vec3 c(i * L / 2, j * L / 2, k * L / 2);
                if (i == 1 && j == 1 && k == 1) continue;
                x.push_back(c);
                x.push_back(c + (c - Vec3(L / 2, L / 2, L / 2)).normalized() * 5e-4);
            }
    auto more = randomPoints(size(100, 1000), Vec3(0, 0, 0), Vec3(L, L, L), 5);
    x.insert(x.end(), more.begin(), more.end());
    const FlatLiquid liquid = FlatLiquid::still(L / 2);
    foam.inject(x, std::vector<Vec3>(x.size(), Vec3::Zero()), std::vector<Scalar>(x.size(), 1e-3));
    run("overlapping walls and corners", foam, &liquid, &box, 25, 0.02, L);
}

TEST(Stability, JetThroughAFoam)
{
    BubbleFoam foam(scene());
    const int n = size(300, 3000);
    const Scalar L = 2.2e-3 * std::cbrt(double(n));
    const BoxContainer box(Vec3(-0.05, 0, -L), Vec3(L + 0.05, L, L), true);
    const FlatLiquid liquid = FlatLiquid::still(L);
    foam.inject(randomPoints(n, Vec3(0, 0, 0), Vec3(L, L, L), 6), std::vector<Vec3>(n, Vec3::Zero()), std::vector<Scalar>(n, 1e-3));
    std::vector<Vec3> jx;
    for (int k = 0; k < 20; ++k) jx.push_back(Vec3(-0.002 - k * 0.002, L / 2, L / 2));
    foam.inject(jx, std::vector<Vec3>(jx.size(), Vec3(5, 0, 0)), std::vector<Scalar>(jx.size(), 6e-4));
    run("5 m/s jet through a foam", foam, &liquid, &box, 15, 0.02, 2 * L);
}

TEST(Stability, PerfectLattice)
{
    BubbleFoam foam(scene());
    const int s = size(6, 12);
    std::vector<Vec3> x;
    const Scalar a = 1.6e-3; // overlapping neighbours, co-spherical points everywhere
    for (int i = 0; i < s; ++i)
        for (int j = 0; j < s; ++j)
            for (int k = 0; k < s; ++k) x.push_back(Vec3(i, j, k) * a);
    const BoxContainer box(Vec3(-1e-3, -1e-3, -1e-3), Vec3(s * a, s * a, s * a + 0.01), true);
    const FlatLiquid liquid = FlatLiquid::still(s * a / 2);
    foam.inject(x, std::vector<Vec3>(x.size(), Vec3::Zero()), std::vector<Scalar>(x.size(), 1e-3));
    run("perfect lattice", foam, &liquid, &box, 25, 0.02, s * a + 0.01);
}

TEST(Stability, ZeroToThreeBubbles)
{
    const BoxContainer box(Vec3(-0.01, -0.01, -0.01), Vec3(0.01, 0.01, 0.01), true);
    const FlatLiquid liquid = FlatLiquid::still(0.0);
    const std::vector<std::vector<Vec3>> sets = {
        {},
        {Vec3(0, 0, -0.005)},
        {Vec3(0, 0, -0.001), Vec3(0.0015, 0, -0.001)},
        {Vec3(0, 0, 0), Vec3(0.0015, 0, 0), Vec3(0.003, 0, 0)},         // collinear
        {Vec3(0, 0, 0), Vec3(0.0015, 0, 0), Vec3(0.00075, 0.0013, 0)},  // coplanar
    };
    for (std::size_t k = 0; k < sets.size(); ++k)
    {
        BubbleFoam foam(scene());
        if (!sets[k].empty())
            foam.inject(sets[k], std::vector<Vec3>(sets[k].size(), Vec3::Zero()), std::vector<Scalar>(sets[k].size(), 1e-3));
        run(std::to_string(sets[k].size()) + " bubbles" + (k == 3 ? " collinear" : k == 4 ? " coplanar" : ""), foam, &liquid, &box, 50, 0.02, 0.02);
    }
}

namespace {

// The table is a report, not a test: each case asserts its bounds as it runs.
class Table : public ::testing::Environment
{
public:
    void TearDown() override
    {
        if (table.empty()) return;
        std::printf("\n%-34s %8s %6s %8s %10s %10s %8s\n", "case", "bubbles", "steps", "max PCG", "max dV/V", "max |v|", "time s");
        for (const Row& r : table)
            std::printf("%-34s %8d %6d %8d %10.3g %10.3g %8.2f\n", r.name.c_str(), r.bubbles, r.steps, r.pcgMax, r.volErr, r.speed, r.seconds);
        std::printf("\n");
    }
};
[[maybe_unused]] ::testing::Environment* const tableReport = ::testing::AddGlobalTestEnvironment(new Table);

} // namespace
