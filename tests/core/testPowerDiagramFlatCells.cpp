// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// PowerDiagram on nearly coplanar sets (bubbles nucleated on a wall, their
// centres on it to round-off), where most cells are nearly flat and their
// frames come from intervals (or, where those are too wide, the exact
// kernel).  Checked against the same bubbles exactly on the wall, whose
// cells are not flat: a hair off the plane moves no volume or film by more
// than a hair.
#include <froth/Constants.h>
#include <froth/PowerDiagram.h>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <random>
#include <vector>

using namespace froth;
using Eigen::Vector3d;

namespace {

struct Result
{
    std::vector<double> volumes, films;
    std::vector<BubblePair> contacts;
};

Result geometryOf(const std::vector<Vector3d>& x, const std::vector<double>& r)
{
    PowerDiagram pd;
    pd.build(x, r);
    pd.computeContactsAndVolumes();
    pd.computeFilmAreas();
    return {pd.volumes(), pd.filmAreas(), pd.contacts()};
}

// Wall bubbles of radii 0.5 .. 1 on z = 0 (centres on the wall), some
// touching, and a few in the bulk above so that the set is three-dimensional.
void wallFoam(std::vector<Vector3d>& x, std::vector<double>& r, int n, unsigned seed)
{
    std::mt19937_64 g(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < n; ++k)
    {
        x.emplace_back(12.0 * u(g), 12.0 * u(g), 0.0);
        r.push_back(0.5 + 0.5 * u(g));
    }
    for (int k = 0; k < 8; ++k)
    {
        x.emplace_back(12.0 * u(g), 12.0 * u(g), 3.0 + 3.0 * u(g));
        r.push_back(0.8);
    }
}

void expectSame(const Result& a, const Result& b, const std::vector<double>& r, const char* what)
{
    ASSERT_EQ(a.volumes.size(), b.volumes.size());
    for (std::size_t i = 0; i < a.volumes.size(); ++i)
    {
        const double ball = 4.0 / 3.0 * pi * r[i] * r[i] * r[i];
        EXPECT_NEAR(a.volumes[i], b.volumes[i], 1e-8 * ball) << what << ", bubble " << i;
    }
    // Contacts by pair: the two sets' vertices may sweep in other orders.
    auto films = [](const Result& x) {
        std::map<std::pair<int, int>, double> m;
        for (std::size_t k = 0; k < x.contacts.size(); ++k)
            m[{std::min(x.contacts[k].i, x.contacts[k].j), std::max(x.contacts[k].i, x.contacts[k].j)}] = x.films[k];
        return m;
    };
    const auto fa = films(a), fb = films(b);
    ASSERT_EQ(fa.size(), fb.size()) << what;
    for (const auto& [pair, area] : fa)
    {
        const auto it = fb.find(pair);
        ASSERT_TRUE(it != fb.end()) << what << ", contact " << pair.first << " " << pair.second;
        const double rr = std::max(r[pair.first], r[pair.second]);
        EXPECT_NEAR(area, it->second, 1e-8 * pi * rr * rr) << what << ", film " << pair.first << " " << pair.second;
    }
}

} // namespace

// Centres a hair (1e-12 to 1e-9 radii) off the wall, either side: the nearly
// flat cells between wall bubbles give the volumes and films of the bubbles
// exactly on it.
TEST(PowerDiagramFlatCells, WallBubblesAHairOffTheWall)
{
    std::vector<Vector3d> x;
    std::vector<double> r;
    wallFoam(x, r, 150, 3);
    const Result onWall = geometryOf(x, r);
    double film = 0.0;
    for (double a : onWall.films) film += a;
    ASSERT_GT(onWall.contacts.size(), 50u);
    ASSERT_GT(film, 0.0);
    for (double hair : {1e-12, 1e-9})
    {
        std::mt19937_64 g(7);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        std::vector<Vector3d> off = x;
        for (std::size_t i = 0; i < 150; ++i) off[i].z() = hair * u(g);
        expectSame(geometryOf(off, r), onWall, r, hair < 1e-10 ? "1e-12 off" : "1e-9 off");
    }
}

// The same wall tilted (its centres rounded to the tilted plane, so a few
// ulps off it): the cells' frames rotate with it.
TEST(PowerDiagramFlatCells, TiltedWallKeepsTheVolumes)
{
    std::vector<Vector3d> x;
    std::vector<double> r;
    wallFoam(x, r, 150, 5);
    const Result flat = geometryOf(x, r);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.3, Vector3d(1.0, 2.0, 0.5).normalized()).toRotationMatrix();
    std::vector<Vector3d> tilted;
    for (const Vector3d& p : x) tilted.push_back(R * p + Vector3d(0.1, 0.2, 0.3));
    expectSame(geometryOf(tilted, r), flat, r, "tilted");
}
