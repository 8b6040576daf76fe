// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// The volume correction's Jacobian (method.md §6, "Volume correction as a
// solve"): volumes carried across a change of the radii agree with a fresh
// geometry to second order, and a Newton pass brings a squeezed foam's
// volumes to their targets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "froth/Topology.h"
#include "froth/VolumeCorrection.h"

using namespace froth;

namespace {

// A wet foam: a jittered cubic lattice of spacing 1.85 mm, radii
// 0.95-1.15 mm, so that every bubble overlaps its six neighbours, none is
// hidden, and every cell has room for its bubble's volume.
Bubbles denseFoam(int side, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<Scalar> U(0, 1);
    Bubbles b;
    for (int i = 0; i < side; ++i)
        for (int j = 0; j < side; ++j)
            for (int k = 0; k < side; ++k)
            {
                const Scalar r = 0.95e-3 + 0.2e-3 * U(rng);
                const Vec3 x = 1.85e-3 * Vec3(i, j, k) + 0.1e-3 * Vec3(U(rng), U(rng), U(rng));
                b.push(BubbleId(b.size()), x, Vec3::Zero(), r, 4.0 / 3.0 * pi * r * r * r, -1);
            }
    return b;
}

Topology measure(const Bubbles& b)
{
    Topology t;
    makePowerDiagramGeometry(false)->compute(b, true, true, t);
    return t;
}

} // namespace

// V(w + dw) = V(w) + J dw + O(dw^2): halving the change quarters the error
// of the carried volumes, and it is far below the change itself.
TEST(VolumeCorrection, CarriedVolumesAgreeToSecondOrder)
{
    const Bubbles b0 = denseFoam(7, 4);
    Topology t0 = measure(b0);
    ASSERT_TRUE(t0.hidden.empty());
    std::mt19937 rng(9);
    std::uniform_real_distribution<Scalar> U(-1, 1);
    std::vector<Scalar> dir(b0.size());
    for (auto& d : dir) d = U(rng);
    auto errors = [&](Scalar eps, Scalar& carriedErr, Scalar& change) {
        Bubbles b = b0;
        for (std::size_t i = 0; i < b.size(); ++i) b.r[i] *= 1 + eps * dir[i];
        Topology t = t0;
        carryVolumes(b, b0.r, volumeJacobian(b0.r, t, b.x), t);
        const Topology fresh = measure(b);
        carriedErr = change = 0;
        for (std::size_t i = 0; i < b.size(); ++i)
        {
            carriedErr = std::max(carriedErr, std::abs(t.volumes[i] - fresh.volumes[i]) / b.V0[i]);
            change = std::max(change, std::abs(t0.volumes[i] - fresh.volumes[i]) / b.V0[i]);
        }
    };
    Scalar e1, c1, e2, c2;
    errors(2e-3, e1, c1);
    errors(1e-3, e2, c2);
    EXPECT_LT(e1, 0.05 * c1);
    EXPECT_LT(e2, 0.05 * c2);
    // Second order: a ratio of 4 (3 leaves room for the contacts whose
    // films start or end within the change).
    EXPECT_GT(e1 / e2, 3.0);
}

// One Newton pass from the measured volumes: the errors of the cells that
// their neighbours cut shrink by at least a factor of 5.
TEST(VolumeCorrection, NewtonPassApproachesTheTargets)
{
    Bubbles b = denseFoam(7, 5);
    const Topology t = measure(b);
    ASSERT_TRUE(t.hidden.empty());
    const std::vector<Scalar> factor(b.size(), 1.0);
    const VolumeError before = volumeError(b, t, factor);
    ASSERT_GT(before.max, 0.02);
    correctVolumesNewton(b, t, b.x, t.volumes, factor, 1.0);
    const VolumeError after = volumeError(b, measure(b), factor);
    EXPECT_LT(after.max, 0.2 * before.max);
    EXPECT_LT(after.mean, 0.2 * before.mean);
}

// Marquardt damping: a bubble on its own is corrected as without it; in a
// closed cluster whose inner volumes are all short by the same share (its
// targets 3 % above their volumes), the undamped pass raises the inner
// weights together, the mode that moves only the rim, and halves the error
// (half a pass); the damped one raises them by far less and leaves the
// error about where it was: that mode is what it holds back, for the
// passes after it.
TEST(VolumeCorrection, DampingLeavesALoneBubbleAndCurbsAClosedClustersCommonMode)
{
    const std::vector<Scalar> one(1, 1.0);
    Bubbles lone;
    lone.push(0, Vec3::Zero(), Vec3::Zero(), 0.9e-3, 4.0 / 3.0 * pi * 1e-9, -1);
    Bubbles lone2 = lone;
    const Topology tl = measure(lone);
    correctVolumesNewton(lone, tl, lone.x, tl.volumes, one, 0.5);
    correctVolumesNewton(lone2, tl, lone2.x, tl.volumes, one, 0.5, 1.0);
    EXPECT_GT(lone.r[0], 0.9e-3);
    EXPECT_NEAR(lone2.r[0], lone.r[0], 1e-12 * lone.r[0]);

    // A dry cluster: balls larger than the cells' corners (r > sqrt(3)/2 of
    // the spacing), so that the inner cells have no free surface.
    const int side = 9;
    Bubbles b0;
    std::mt19937 rng(6);
    std::uniform_real_distribution<Scalar> U(0, 1);
    for (int i = 0; i < side; ++i)
        for (int j = 0; j < side; ++j)
            for (int k = 0; k < side; ++k)
            {
                const Scalar r = 1.7e-3 + 0.05e-3 * U(rng);
                b0.push(BubbleId(b0.size()), 1.85e-3 * Vec3(i, j, k) + 0.05e-3 * Vec3(U(rng), U(rng), U(rng)), Vec3::Zero(), r,
                        4.0 / 3.0 * pi * r * r * r, -1);
            }
    // The targets of the measured foam, the inner ones 3 % larger.
    const Topology t0 = measure(b0);
    ASSERT_TRUE(t0.hidden.empty());
    std::vector<std::uint8_t> inner(b0.size(), 0);
    for (int i = 0; i < side; ++i)
        for (int j = 0; j < side; ++j)
            for (int k = 0; k < side; ++k)
                inner[(i * side + j) * side + k] = std::min({i, j, k, side - 1 - i, side - 1 - j, side - 1 - k}) >= 2;
    for (std::size_t i = 0; i < b0.size(); ++i) b0.V0[i] = t0.volumes[i] * (inner[i] ? 1.03 : 1.0);
    const std::vector<Scalar> factor(b0.size(), 1.0);
    Bubbles plain = b0, damped = b0;
    correctVolumesNewton(plain, t0, plain.x, t0.volumes, factor, 0.5);
    correctVolumesNewton(damped, t0, damped.x, t0.volumes, factor, 0.5, 1.0);
    Scalar plainRaise = 0, dampedRaise = 0, count = 0;
    for (std::size_t i = 0; i < b0.size(); ++i)
        if (inner[i])
        {
            plainRaise += plain.r[i] / b0.r[i] - 1;
            dampedRaise += damped.r[i] / b0.r[i] - 1;
            ++count;
        }
    plainRaise /= count;
    dampedRaise /= count;
    const Scalar before = volumeError(b0, t0, factor).mean, afterPlain = volumeError(plain, measure(plain), factor).mean,
                 afterDamped = volumeError(damped, measure(damped), factor).mean;
    std::printf("inner radii raised by %.3g undamped, %.3g damped; mean volume error %.3g -> %.3g, %.3g\n", plainRaise,
                dampedRaise, before, afterPlain, afterDamped);
    EXPECT_GT(plainRaise, 0);
    EXPECT_LT(dampedRaise, 0.5 * plainRaise);
    EXPECT_LT(afterPlain, 0.6 * before);
    EXPECT_LT(afterDamped, 1.01 * before);
}
