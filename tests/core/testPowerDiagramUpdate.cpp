// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// PowerDiagram::update keeps the triangulation across steps only when it is
// still the regular one.  Whatever it decides, every result must equal that of
// a fresh build of the same bubbles: contacts and weak neighbours pair for
// pair, hidden bubbles and volumes to round-off.  The foams move by small
// random steps (kept), creeping ones (mended by flips), large ones
// (rebuilt), and in ways that must force a
// rebuild: a hidden bubble that grows out, a bubble that swallows another.
#include <froth/PowerDiagram.h>
#include <froth/RandomFoam.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

using namespace froth;

namespace {

std::set<std::pair<int, int>> pairSet(const std::vector<BubblePair>& v)
{
    std::set<std::pair<int, int>> s;
    for (const BubblePair& p : v) s.insert({p.i, p.j});
    return s;
}

struct Balls
{
    std::vector<double> x, y, z, r;
    std::size_t size() const { return r.size(); }
};

Balls fromFoam(const RandomFoam& f) { return {f.x, f.y, f.z, f.r}; }

// Moves every centre by up to `step` of its radius and scales every radius by
// up to 1 +- `grow`.
void jitter(Balls& b, double step, double grow, std::mt19937_64& rng)
{
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (std::size_t i = 0; i < b.size(); ++i)
    {
        b.x[i] += step * b.r[i] * u(rng);
        b.y[i] += step * b.r[i] * u(rng);
        b.z[i] += step * b.r[i] * u(rng);
        b.r[i] *= 1.0 + grow * u(rng);
    }
}

// The updated diagram against a fresh build of the same balls.
void expectSameAsFreshBuild(PowerDiagram& updated, const Balls& b)
{
    PowerDiagram fresh;
    fresh.build(b.size(), b.x.data(), b.y.data(), b.z.data(), b.r.data());
    fresh.computeContactsAndVolumes();
    updated.computeContactsAndVolumes();
    EXPECT_EQ(pairSet(updated.contacts()), pairSet(fresh.contacts()));
    EXPECT_EQ(pairSet(updated.weakNeighbours()), pairSet(fresh.weakNeighbours()));
    EXPECT_EQ(updated.hidden(), fresh.hidden());
    ASSERT_EQ(updated.volumes().size(), b.size());
    for (std::size_t i = 0; i < b.size(); ++i)
    {
        const double scale = 4.18879 * b.r[i] * b.r[i] * b.r[i];
        EXPECT_NEAR(updated.volumes()[i], fresh.volumes()[i], 1e-10 * scale) << "bubble " << i;
    }
    updated.computeFilmAreas();
    fresh.computeFilmAreas();
    double a = 0, f = 0;
    for (double v : updated.filmAreas()) a += v;
    for (double v : fresh.filmAreas()) f += v;
    EXPECT_NEAR(a, f, 1e-10 * f);
}

} // namespace

TEST(PowerDiagramUpdate, SmallStepsKeepTheTriangulation)
{
    Balls b = fromFoam(makeRandomFoam(3000, 5, 10.0));
    PowerDiagram pd;
    pd.build(b.size(), b.x.data(), b.y.data(), b.z.data(), b.r.data());
    std::mt19937_64 rng(7);
    int kept = 0;
    for (int step = 0; step < 10; ++step)
    {
        jitter(b, 1e-6, 1e-6, rng);
        kept += pd.update(b.size(), b.x.data(), b.y.data(), b.z.data(), b.r.data());
        expectSameAsFreshBuild(pd, b);
    }
    EXPECT_EQ(kept, 10);
}

// A foam creeping a thousandth of a radius a step flips a few cells in a
// thousand: the flips mend them in place (no rebuild), and the result is
// the fresh build's.
TEST(PowerDiagramUpdate, CreepingStepsAreMendedByFlips)
{
    Balls b = fromFoam(makeRandomFoam(3000, 11, 10.0));
    PowerDiagram pd;
    pd.build(b.size(), b.x.data(), b.y.data(), b.z.data(), b.r.data());
    std::mt19937_64 rng(12);
    int kept = 0;
    std::size_t flips = 0, repairs = 0;
    for (int step = 0; step < 10; ++step)
    {
        jitter(b, 1e-3, 1e-4, rng);
        kept += pd.update(b.size(), b.x.data(), b.y.data(), b.z.data(), b.r.data());
        flips += pd.lastFlips();
        repairs += pd.lastRepairs();
        expectSameAsFreshBuild(pd, b);
    }
    EXPECT_EQ(kept, 10);
    EXPECT_GT(flips, 10u);
    // Reinsertions only for what flips cannot mend (inverted slivers, the
    // hull, a larger share of a small foam): fewer than the flips.
    EXPECT_LT(repairs, flips);
}

// Vertices that flips cannot mend are removed and inserted again.  Two
// diagrams at other heap addresses, fed the same steps, must agree bit for bit
// (CGAL orders the hole of a removal by its handles: see Triangulation.h).
TEST(PowerDiagramUpdate, RepairsRepeatBitForBitWhateverTheHeap)
{
    const Balls start = fromFoam(makeRandomFoam(2000, 13, 10.0));
    auto run = [&](std::size_t padding) {
        std::vector<std::vector<char>> heap(padding, std::vector<char>(4096 + 64 * padding));
        Balls b = start;
        PowerDiagram pd;
        pd.build(b.size(), b.x.data(), b.y.data(), b.z.data(), b.r.data());
        std::mt19937_64 rng(14);
        std::vector<double> volumes;
        std::vector<std::pair<int, int>> contacts;
        std::size_t repairs = 0;
        for (int step = 0; step < 8; ++step)
        {
            jitter(b, 2e-3, 1e-4, rng);
            pd.update(b.size(), b.x.data(), b.y.data(), b.z.data(), b.r.data());
            repairs += pd.lastRepairs();
            pd.computeContactsAndVolumes();
            volumes.insert(volumes.end(), pd.volumes().begin(), pd.volumes().end());
            for (const BubblePair& p : pd.contacts()) contacts.push_back({p.i, p.j});
        }
        return std::make_tuple(volumes, contacts, repairs);
    };
    const auto a = run(1), b = run(97);
    EXPECT_GT(std::get<2>(a), 0u); // the removal path was taken
    EXPECT_EQ(std::get<2>(a), std::get<2>(b));
    EXPECT_TRUE(std::get<1>(a) == std::get<1>(b)) << "contacts differ in order or membership";
    ASSERT_EQ(std::get<0>(a).size(), std::get<0>(b).size());
    std::size_t differ = 0;
    for (std::size_t k = 0; k < std::get<0>(a).size(); ++k) differ += std::get<0>(a)[k] != std::get<0>(b)[k];
    EXPECT_EQ(differ, 0u) << "volumes not bit for bit the same";
}

// Bubbles that leave and arrive between two steps (the dynamics splits lone
// bubbles off and merges them back) keep the rest's triangulation; the
// others are renumbered, some hidden ones among them.
TEST(PowerDiagramUpdate, ChangedSetsKeepTheTriangulation)
{
    Balls b = fromFoam(makeRandomFoam(3000, 13, 10.0));
    PowerDiagram pd;
    pd.build(b.size(), b.x.data(), b.y.data(), b.z.data(), b.r.data());
    ASSERT_FALSE(pd.hidden().empty());
    std::mt19937_64 rng(14);
    const Balls pool = fromFoam(makeRandomFoam(3000, 15, 10.0));
    int kept = 0;
    for (int step = 0; step < 6; ++step)
    {
        // Every 100th bubble leaves, 20 others arrive, in a new order.
        Balls next;
        std::vector<std::int32_t> previous;
        for (std::size_t i = 0; i < b.size(); ++i)
            if ((i + step) % 100 != 0)
            {
                next.x.push_back(b.x[i]); next.y.push_back(b.y[i]); next.z.push_back(b.z[i]); next.r.push_back(b.r[i]);
                previous.push_back(std::int32_t(i));
            }
        for (int k = 0; k < 20; ++k)
        {
            const std::size_t j = (97 * (20 * step + k)) % pool.size();
            next.x.push_back(pool.x[j]); next.y.push_back(pool.y[j]); next.z.push_back(pool.z[j]); next.r.push_back(pool.r[j]);
            previous.push_back(-1);
        }
        std::vector<std::size_t> order(next.size());
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
        std::shuffle(order.begin(), order.end(), rng);
        Balls shuffled;
        std::vector<std::int32_t> prev(order.size());
        for (std::size_t i = 0; i < order.size(); ++i)
        {
            const std::size_t o = order[i];
            shuffled.x.push_back(next.x[o]); shuffled.y.push_back(next.y[o]); shuffled.z.push_back(next.z[o]); shuffled.r.push_back(next.r[o]);
            prev[i] = previous[o];
        }
        jitter(shuffled, 1e-4, 1e-5, rng);
        kept += pd.update(shuffled.size(), shuffled.x.data(), shuffled.y.data(), shuffled.z.data(), shuffled.r.data(),
                          prev.data());
        expectSameAsFreshBuild(pd, shuffled);
        b = shuffled;
    }
    EXPECT_EQ(kept, 6);
    // A tenth leaving: a rebuild is cheaper, and the result the same.
    Balls fewer;
    std::vector<std::int32_t> prev;
    for (std::size_t i = 0; i < b.size(); ++i)
        if (i % 10 != 0)
        {
            fewer.x.push_back(b.x[i]); fewer.y.push_back(b.y[i]); fewer.z.push_back(b.z[i]); fewer.r.push_back(b.r[i]);
            prev.push_back(std::int32_t(i));
        }
    EXPECT_FALSE(pd.update(fewer.size(), fewer.x.data(), fewer.y.data(), fewer.z.data(), fewer.r.data(), prev.data()));
    expectSameAsFreshBuild(pd, fewer);
    b = fewer;
    // A map that names a bubble twice is refused.
    std::vector<std::int32_t> twice(b.size(), 0);
    EXPECT_THROW(pd.update(b.size(), b.x.data(), b.y.data(), b.z.data(), b.r.data(), twice.data()), std::invalid_argument);
}

TEST(PowerDiagramUpdate, LargeStepsRebuild)
{
    Balls b = fromFoam(makeRandomFoam(2000, 6, 10.0));
    PowerDiagram pd;
    pd.build(b.size(), b.x.data(), b.y.data(), b.z.data(), b.r.data());
    std::mt19937_64 rng(8);
    int kept = 0;
    for (int step = 0; step < 5; ++step)
    {
        jitter(b, 0.3, 0.05, rng);
        kept += pd.update(b.size(), b.x.data(), b.y.data(), b.z.data(), b.r.data());
        expectSameAsFreshBuild(pd, b);
    }
    EXPECT_EQ(kept, 0); // most cells fail each time: rebuilt
}

void mixedSteps(bool inputOrder)
{
    // Steps between the two regimes: some kept, some rebuilt; every one exact.
    Balls b = fromFoam(makeRandomFoam(1500, 9, 12.0));
    PowerDiagram pd;
    pd.setInputOrder(inputOrder);
    pd.build(b.size(), b.x.data(), b.y.data(), b.z.data(), b.r.data());
    std::mt19937_64 rng(10);
    std::size_t repairs = 0;
    int kept = 0;
    for (int step = 0; step < 12; ++step)
    {
        jitter(b, step % 3 == 0 ? 3e-2 : 1e-4, 1e-4, rng);
        kept += pd.update(b.size(), b.x.data(), b.y.data(), b.z.data(), b.r.data());
        repairs += pd.lastRepairs();
        expectSameAsFreshBuild(pd, b);
        // In input order the contacts come by their first bubble.
        if (inputOrder)
            EXPECT_TRUE(std::is_sorted(pd.contacts().begin(), pd.contacts().end(),
                                       [](const BubblePair& p, const BubblePair& q) { return p.i < q.i; }));
    }
    // The large steps rebuild; the small ones, the step after each too,
    // are repaired in place.
    EXPECT_EQ(kept, 8);
    EXPECT_GT(repairs, 0u); // and the repairs were exercised
}

TEST(PowerDiagramUpdate, MixedStepsAlwaysMatchAFreshBuild) { mixedSteps(false); }

// Numbered in the input's order: the same results (the rebuilds also insert
// in the last sorted build's order).
TEST(PowerDiagramUpdate, MixedStepsMatchAFreshBuildInInputOrder) { mixedSteps(true); }

TEST(PowerDiagramUpdate, HiddenBubbleThatGrowsOutIsSeen)
{
    // Bubble 1 sits inside bubble 0, hidden; then it grows past it.
    Balls b{{0, 0.2, 3, 0, 0}, {0, 0, 0, 3, 0}, {0, 0, 0, 0, 3}, {1.0, 0.3, 1.0, 1.0, 1.0}};
    PowerDiagram pd;
    pd.build(b.size(), b.x.data(), b.y.data(), b.z.data(), b.r.data());
    ASSERT_EQ(pd.hidden(), std::vector<std::int32_t>{1});
    b.r[1] = 1.5;
    EXPECT_TRUE(pd.update(b.size(), b.x.data(), b.y.data(), b.z.data(), b.r.data()));
    EXPECT_EQ(pd.lastRepairs(), 1u); // inserted
    EXPECT_TRUE(pd.hidden().empty());
    expectSameAsFreshBuild(pd, b);
}

TEST(PowerDiagramUpdate, BubbleThatIsSwallowedBecomesHidden)
{
    Balls b{{0, 0.5, 3, 0, 0}, {0, 0, 0, 3, 0}, {0, 0, 0, 0, 3}, {1.0, 0.8, 1.0, 1.0, 1.0}};
    PowerDiagram pd;
    pd.build(b.size(), b.x.data(), b.y.data(), b.z.data(), b.r.data());
    ASSERT_TRUE(pd.hidden().empty());
    b.r[0] = 2.0; // now bubble 1 has no power cell
    pd.update(b.size(), b.x.data(), b.y.data(), b.z.data(), b.r.data()); // 5 vertices: rebuilt
    EXPECT_EQ(pd.hidden(), std::vector<std::int32_t>{1});
    expectSameAsFreshBuild(pd, b);
}

TEST(PowerDiagramUpdate, OtherCountsAndLowDimensionsRebuild)
{
    PowerDiagram pd;
    Balls b{{0, 1.5}, {0, 0}, {0, 0}, {1.0, 1.0}};
    pd.build(b.size(), b.x.data(), b.y.data(), b.z.data(), b.r.data());
    EXPECT_FALSE(pd.update(b.size(), b.x.data(), b.y.data(), b.z.data(), b.r.data())); // dimension 1
    expectSameAsFreshBuild(pd, b);
    Balls c = fromFoam(makeRandomFoam(200, 3, 10.0));
    EXPECT_FALSE(pd.update(c.size(), c.x.data(), c.y.data(), c.z.data(), c.r.data())); // other n
    expectSameAsFreshBuild(pd, c);
    EXPECT_TRUE(pd.update(c.size(), c.x.data(), c.y.data(), c.z.data(), c.r.data())); // unchanged
    expectSameAsFreshBuild(pd, c);
    PowerDiagram empty;
    EXPECT_FALSE(empty.update(0, nullptr, nullptr, nullptr, nullptr));
    EXPECT_THROW(pd.update(c.size(), c.x.data(), c.r.data(), c.z.data(), std::vector<double>(c.size(), -1.0).data()),
                 std::invalid_argument);
}

TEST(PowerDiagramUpdate, TranslatedLatticeIsKept)
{
    // A perfect lattice (cospherical points, symbolic perturbation) moved
    // rigidly keeps its perturbed triangulation.
    Balls b;
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j)
            for (int k = 0; k < 5; ++k)
            {
                b.x.push_back(i);
                b.y.push_back(j);
                b.z.push_back(k);
                b.r.push_back(0.6);
            }
    PowerDiagram pd;
    pd.build(b.size(), b.x.data(), b.y.data(), b.z.data(), b.r.data());
    for (double& v : b.x) v += 0.25;
    for (double& v : b.z) v -= 0.5;
    EXPECT_TRUE(pd.update(b.size(), b.x.data(), b.y.data(), b.z.data(), b.r.data()));
    expectSameAsFreshBuild(pd, b);
}

// Films in the sweep of the contacts and volumes: the same numbers, bit for
// bit, as the two sweeps, on a fresh and on a kept triangulation (hull
// facets, hidden bubbles and a creeping step included).
TEST(PowerDiagramUpdate, OneSweepGivesTheFilmsOfTwo)
{
    Balls b = fromFoam(makeRandomFoam(3000, 17, 10.0));
    PowerDiagram one, two;
    for (PowerDiagram* pd : {&one, &two}) pd->build(b.size(), b.x.data(), b.y.data(), b.z.data(), b.r.data());
    ASSERT_FALSE(one.hidden().empty());
    std::mt19937_64 rng(18);
    for (int step = 0; step < 3; ++step)
    {
        one.computeContactsVolumesAndFilms();
        two.computeContactsAndVolumes();
        two.computeFilmAreas();
        ASSERT_EQ(pairSet(one.contacts()), pairSet(two.contacts()));
        EXPECT_TRUE(one.volumes() == two.volumes());
        ASSERT_EQ(one.filmAreas().size(), two.filmAreas().size());
        std::size_t differ = 0, films = 0;
        for (std::size_t k = 0; k < one.filmAreas().size(); ++k)
        {
            differ += one.filmAreas()[k] != two.filmAreas()[k];
            films += one.filmAreas()[k] > 0;
        }
        EXPECT_EQ(differ, 0u);
        EXPECT_GT(films, one.contacts().size() / 2);
        jitter(b, 1e-3, 1e-4, rng);
        for (PowerDiagram* pd : {&one, &two}) pd->update(b.size(), b.x.data(), b.y.data(), b.z.data(), b.r.data());
    }
}
