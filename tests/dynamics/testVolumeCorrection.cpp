// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// The volume correction's Jacobian (method.md §6, "Volume correction as a
// solve"): volumes carried across a change of the radii agree with a fresh
// geometry to second order, and a Newton pass brings a squeezed foam's
// volumes to their targets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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
