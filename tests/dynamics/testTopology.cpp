// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// The dynamics' view of the geometry: hidden bubbles get a contact with every
// ball they overlap, and nothing else changes.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "froth/Topology.h"

using namespace froth;

namespace {


Bubbles randomBubbles(int n, unsigned seed, bool outlier, bool flat = false)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<Scalar> U(0, 1);
    Bubbles b;
    for (int i = 0; i < n; ++i)
    {
        // Radii spread 20x in a dense box: the small ones are often hidden.
        const Scalar r = 0.1e-3 + 1.9e-3 * std::pow(U(rng), 3);
        b.push(BubbleId(i), Vec3(U(rng), U(rng), flat ? 0.0 : U(rng)) * 0.02, Vec3::Zero(), r, 4.0 / 3.0 * pi * r * r * r, -1);
    }
    // One bubble far away (in the plane of a flat set): the grid must not
    // grow with the bounding box.
    if (outlier) b.push(BubbleId(n), flat ? Vec3(5e3, -3e3, 0.0) : Vec3(5.0, -3.0, 40.0), Vec3::Zero(), 1e-3, 4.0 / 3.0 * pi * 1e-9, -1);
    return b;
}

typedef std::set<std::pair<std::int32_t, std::int32_t>> PairSet;

} // namespace

TEST(Topology, HiddenBubblesTouchEveryBallTheyOverlap)
{
    for (const int set : {0, 1, 2})
    {
        const bool outlier = set > 0, flat = set == 2;
        const Bubbles b = randomBubbles(flat ? 1500 : 3000, 7, outlier, flat);
        Topology t;
        makePowerDiagramGeometry(false)->compute(b, false, false, t);
        ASSERT_GT(t.hidden.size(), flat ? 5u : 20u) << "the test set must have hidden bubbles";
        std::vector<std::uint8_t> isHidden(b.size(), 0);
        for (auto h : t.hidden) isHidden[h] = 1;
        // Brute force: every overlapping pair with a hidden end.
        PairSet expected;
        for (auto h : t.hidden)
            for (std::size_t j = 0; j < b.size(); ++j)
            {
                if (std::int32_t(j) == h) continue;
                const Scalar rr = b.r[h] + b.r[j];
                if ((b.x[h] - b.x[j]).squaredNorm() < rr * rr)
                    expected.insert({std::min<std::int32_t>(h, j), std::max<std::int32_t>(h, j)});
            }
        PairSet got;
        std::size_t withHidden = 0;
        for (const auto& [i, j] : t.contacts)
        {
            ASSERT_LT(i, j);
            if (!isHidden[i] && !isHidden[j]) continue;
            ++withHidden;
            got.insert({i, j});
        }
        EXPECT_EQ(withHidden, got.size()) << "a hidden contact was listed twice";
        EXPECT_EQ(got, expected);
    }
}
