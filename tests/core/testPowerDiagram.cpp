// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// PowerDiagram on small and degenerate sets, against closed forms (method.md
// §3 and §9).  Tolerances 1e-12 relative: every expected value is a closed
// form evaluated in double; the code under test sums a handful of closed-form
// pieces, so only round-off (~1e-15 per term) separates them.
#include <froth/BallGeometry.h>
#include <froth/Constants.h>
#include <froth/PowerDiagram.h>

#include "../../src/core/src/Atan2.h"     // internal: the sweep's atan2
#include "../../src/core/src/DiskClip.h"  // internal: the film clipping
#include "../../src/core/src/EdgeTable.h" // internal: the Delaunay edges

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

using namespace froth;
using Eigen::Vector3d;

namespace {

constexpr double tol = 1e-12;

double ballVolume(double r) { return 4.0 / 3.0 * pi * r * r * r; }

// Plane of the pair at this distance from x_i (method.md §3).
double planeFrom(double d, double ri, double rj) { return (d * d + ri * ri - rj * rj) / (2.0 * d); }

std::set<std::pair<int, int>> pairSet(const std::vector<BubblePair>& v)
{
    std::set<std::pair<int, int>> s;
    for (const BubblePair& p : v)
    {
        EXPECT_LT(p.i, p.j);
        s.insert({p.i, p.j});
    }
    return s;
}

void computeAll(PowerDiagram& pd)
{
    pd.computeContactsAndVolumes();
    pd.computeFilmAreas();
    for (double v : pd.volumes()) EXPECT_TRUE(std::isfinite(v));
    for (double a : pd.filmAreas()) EXPECT_TRUE(std::isfinite(a));
}

double filmOf(const PowerDiagram& pd, int i, int j)
{
    for (std::size_t k = 0; k < pd.contacts().size(); ++k)
        if (pd.contacts()[k].i == i && pd.contacts()[k].j == j) return pd.filmAreas()[k];
    ADD_FAILURE() << "no contact " << i << " " << j;
    return -1.0;
}

} // namespace

TEST(PowerDiagram, Empty)
{
    PowerDiagram pd;
    pd.build({}, {});
    computeAll(pd);
    EXPECT_EQ(pd.dimension(), -1);
    EXPECT_TRUE(pd.contacts().empty());
    EXPECT_TRUE(pd.volumes().empty());
    EXPECT_TRUE(pd.hidden().empty());
}

TEST(PowerDiagram, OneBubble)
{
    PowerDiagram pd;
    pd.build({Vector3d(1, 2, 3)}, {0.7});
    computeAll(pd);
    EXPECT_EQ(pd.dimension(), 0);
    ASSERT_EQ(pd.volumes().size(), 1u);
    EXPECT_NEAR(pd.volumes()[0], ballVolume(0.7), tol * ballVolume(0.7));
}

TEST(PowerDiagram, TwoBubblesTouching)
{
    const double ri = 1.0, rj = 0.6, d = 1.3;
    PowerDiagram pd;
    pd.build({Vector3d(0.1, 0.2, 0.3), Vector3d(0.1, 0.2, 0.3) + d * Vector3d(1, 2, 2) / 3.0}, {ri, rj});
    computeAll(pd);
    EXPECT_EQ(pd.dimension(), 1);
    const double a = planeFrom(d, ri, rj);
    const double vi = ballVolume(ri) - capVolume(ri, a);
    const double vj = ballVolume(rj) - capVolume(rj, d - a);
    EXPECT_NEAR(pd.volumes()[0], vi, tol * vi);
    EXPECT_NEAR(pd.volumes()[1], vj, tol * vj);
    ASSERT_EQ(pd.contacts().size(), 1u);
    EXPECT_TRUE(pd.weakNeighbours().empty());
    const double film = pi * (ri * ri - a * a);
    EXPECT_NEAR(filmOf(pd, 0, 1), film, tol * film);
}

TEST(PowerDiagram, TwoBubblesApart)
{
    PowerDiagram pd;
    pd.build({Vector3d(0, 0, 0), Vector3d(2.5, 0, 0)}, {1.0, 1.4});
    computeAll(pd);
    EXPECT_TRUE(pd.contacts().empty());
    ASSERT_EQ(pd.weakNeighbours().size(), 1u);
    EXPECT_NEAR(pd.volumes()[0], ballVolume(1.0), tol * ballVolume(1.0));
    EXPECT_NEAR(pd.volumes()[1], ballVolume(1.4), tol * ballVolume(1.4));
}

// A small bubble whose centre lies beyond the plane: x_i is outside its own
// power cell (negative a), the cap is more than half the ball.
TEST(PowerDiagram, TwoBubblesSmallInsideBigSide)
{
    const double ri = 0.5, rj = 1.5, d = 1.2;
    PowerDiagram pd;
    pd.build({Vector3d(0, 0, 0), Vector3d(0, d, 0)}, {ri, rj});
    computeAll(pd);
    const double a = planeFrom(d, ri, rj);
    ASSERT_LT(a, 0.0);
    const double vi = ballVolume(ri) - capVolume(ri, a);
    const double vj = ballVolume(rj) - capVolume(rj, d - a);
    EXPECT_NEAR(pd.volumes()[0], vi, tol * vi);
    EXPECT_NEAR(pd.volumes()[1], vj, tol * vj);
    const double film = pi * (ri * ri - a * a);
    EXPECT_NEAR(filmOf(pd, 0, 1), film, tol * film);
}

// Three collinear bubbles (dimension 1): the middle one loses two caps.
TEST(PowerDiagram, ThreeCollinear)
{
    const double r[3] = {1.0, 0.8, 1.1};
    const double d01 = 1.5, d12 = 1.6;
    PowerDiagram pd;
    // Out of order along the line on purpose.
    pd.build({Vector3d(0, 0, d01), Vector3d(0, 0, 0), Vector3d(0, 0, d01 + d12)}, {r[1], r[0], r[2]});
    computeAll(pd);
    EXPECT_EQ(pd.dimension(), 1);
    const double a01 = planeFrom(d01, r[0], r[1]), a12 = planeFrom(d12, r[1], r[2]);
    const double v0 = ballVolume(r[0]) - capVolume(r[0], a01);
    const double v1 = ballVolume(r[1]) - capVolume(r[1], d01 - a01) - capVolume(r[1], a12);
    const double v2 = ballVolume(r[2]) - capVolume(r[2], d12 - a12);
    EXPECT_NEAR(pd.volumes()[1], v0, tol * v0);
    EXPECT_NEAR(pd.volumes()[0], v1, tol * v1);
    EXPECT_NEAR(pd.volumes()[2], v2, tol * v2);
    EXPECT_EQ(pairSet(pd.contacts()), (std::set<std::pair<int, int>>{{0, 1}, {0, 2}}));
    EXPECT_NEAR(filmOf(pd, 0, 2), pi * (r[1] * r[1] - a12 * a12), tol);
}

// Bubbles whose pairwise lenses do not meet a third ball: the caps of one
// ball are disjoint (they lie in different lenses), so V_i = ball - caps.
// `points` are lattice-like sets of equal balls at spacing s.
void expectBallMinusCaps(const std::vector<Vector3d>& points, double r, double s, int expectDim)
{
    PowerDiagram pd;
    pd.build(points, std::vector<double>(points.size(), r));
    computeAll(pd);
    EXPECT_EQ(pd.dimension(), expectDim);
    EXPECT_TRUE(pd.hidden().empty());
    std::set<std::pair<int, int>> expectContacts;
    for (std::size_t i = 0; i < points.size(); ++i)
    {
        int neighbours = 0;
        for (std::size_t j = 0; j < points.size(); ++j)
            if (j != i && (points[i] - points[j]).norm() < s * 1.0001)
            {
                ++neighbours;
                if (i < j) expectContacts.insert({int(i), int(j)});
            }
        const double v = ballVolume(r) - neighbours * capVolume(r, 0.5 * s);
        EXPECT_NEAR(pd.volumes()[i], v, tol * v) << "bubble " << i;
    }
    EXPECT_EQ(pairSet(pd.contacts()), expectContacts);
    for (double a : pd.filmAreas()) EXPECT_NEAR(a, pi * (r * r - 0.25 * s * s), tol);
}

TEST(PowerDiagram, TriangleOfThree)
{
    // Equilateral triangle, side 1.6, r = 0.9: pairs overlap, no triple point
    // (circumradius 0.924 > 0.9).
    const double s = 1.6;
    expectBallMinusCaps({Vector3d(0, 0, 0), Vector3d(s, 0, 0), Vector3d(0.5 * s, std::sqrt(0.75) * s, 0)}, 0.9, s,
                        2);
}

TEST(PowerDiagram, SquareOfFourCoplanar)
{
    // Cocircular: 4 points of a square, diagonal pairs are weak neighbours or
    // not Delaunay at all (CGAL picks one diagonal).
    const double s = 1.0;
    expectBallMinusCaps({Vector3d(0, 0, 0), Vector3d(s, 0, 0), Vector3d(s, s, 0), Vector3d(0, s, 0)}, 0.6, s, 2);
}

TEST(PowerDiagram, CubicLattice)
{
    // 4x4x4 simple cubic lattice, spacing 1, r = 0.65 (0.5 < r < 0.707: the
    // six caps of a cube cell are disjoint): every 8 points are cospherical.
    std::vector<Vector3d> p;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 4; ++k) p.emplace_back(i, j, k);
    expectBallMinusCaps(p, 0.65, 1.0, 3);
}

TEST(PowerDiagram, PlanarLattice)
{
    std::vector<Vector3d> p;
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j) p.emplace_back(i, j, 7.0);
    expectBallMinusCaps(p, 0.6, 1.0, 2);
}

TEST(PowerDiagram, CubicLatticeEdgesOverlap)
{
    // r = 0.8: caps overlap along the cube edges, but r < sqrt(3)/2 so the
    // cell corners stay outside.  An interior bubble is ball ∩ unit cube;
    // the union of all balls is the sum of the volumes.  Cross-check the
    // interior value with the direct tiling of the cube (48 orthoschemes).
    std::vector<Vector3d> p;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) p.emplace_back(i, j, k);
    PowerDiagram pd;
    pd.build(p, std::vector<double>(p.size(), 0.8));
    computeAll(pd);
    const double inner = 48.0 * orthoscheme<Part::Full>(0.5, 0.5, 0.5, 0.8);
    EXPECT_NEAR(pd.volumes()[13], inner, tol * inner);
    // Sanity of the reference: inside the unit cube, and above ball minus
    // six caps (those overlap, so subtracting all six removes too much).
    EXPECT_LT(inner, 1.0);
    EXPECT_GT(inner, ballVolume(0.8) - 6.0 * capVolume(0.8, 0.5) + 1e-3);
}

TEST(PowerDiagram, DuplicatesAreHidden)
{
    PowerDiagram pd;
    pd.build({Vector3d(0, 0, 0), Vector3d(1.5, 0, 0), Vector3d(0, 0, 0), Vector3d(0, 0, 0)}, {1.0, 1.0, 1.0, 1.0});
    computeAll(pd);
    ASSERT_EQ(pd.hidden().size(), 2u);
    // Exactly one of bubbles 0, 2, 3 is kept; it gets the volume, the others 0.
    double sum = 0.0;
    int kept = -1;
    for (int i : {0, 2, 3})
    {
        sum += pd.volumes()[i];
        if (std::find(pd.hidden().begin(), pd.hidden().end(), i) == pd.hidden().end()) kept = i;
    }
    ASSERT_GE(kept, 0);
    ASSERT_EQ(pd.duplicates().size(), 2u);
    for (const BubblePair& d : pd.duplicates())
    {
        EXPECT_EQ(d.j, kept);
        EXPECT_NE(d.i, kept);
    }
    const double v = ballVolume(1.0) - capVolume(1.0, 0.75);
    EXPECT_NEAR(sum, v, tol * v);
    EXPECT_NEAR(pd.volumes()[kept], v, tol * v);
    EXPECT_EQ(pairSet(pd.contacts()), (std::set<std::pair<int, int>>{{std::min(kept, 1), std::max(kept, 1)}}));
}

TEST(PowerDiagram, NestedBubbles)
{
    // Bubble 1 is concentric with the big bubble 0: no power cell (hidden).
    // Bubble 2 lies inside bubble 0 off-centre: it has a cell, but the cell
    // misses its ball (volume 0) and it is a weak neighbour, not a contact.
    PowerDiagram pd;
    pd.build({Vector3d(0, 0, 0), Vector3d(0, 0, 0), Vector3d(0.5, 0, 0), Vector3d(0.3, 2.2, 0.1),
              Vector3d(-0.2, 0.4, 2.5)},
             {1.0, 0.3, 0.1, 0.4, 0.3});
    computeAll(pd);
    EXPECT_EQ(pd.hidden(), std::vector<std::int32_t>{1});
    EXPECT_TRUE(pd.duplicates().empty()); // hidden, but no duplicate
    EXPECT_EQ(pd.volumes()[1], 0.0);
    EXPECT_NEAR(pd.volumes()[2], 0.0, 1e-15);
    for (const BubblePair& c : pd.contacts()) EXPECT_TRUE(c.i != 2 && c.j != 2 && c.i != 1 && c.j != 1);
    EXPECT_NEAR(pd.volumes()[0], ballVolume(1.0), tol);
    EXPECT_NEAR(pd.volumes()[3], ballVolume(0.4), tol);
}

TEST(PowerDiagram, RejectsInvalidInput)
{
    PowerDiagram pd;
    EXPECT_THROW(pd.build({Vector3d(0, 0, 0)}, {-1.0}), std::invalid_argument);
    EXPECT_THROW(pd.build({Vector3d(0, NAN, 0)}, {1.0}), std::invalid_argument);
    EXPECT_THROW(pd.build({Vector3d(0, 0, 0)}, {1.0, 2.0}), std::invalid_argument);
}

TEST(DiskClip, FarPolygonVerticesKeepTheFilmOnItsDisk)
{
    // The half-plane x < rho/2 as a quadrilateral whose far corners are 1e6
    // radii away (a power face closed by a nearly flat cell's orthocentre):
    // every point of the film stays on the disk, the area is the disk minus
    // the cap beyond x = rho/2.
    const double rho = 2e-3, c = 0.5 * rho;
    for (double far : {10.0, 1e3, 1e6, 1e9})
    {
        const double F = far * rho;
        std::vector<froth::Point2> poly{{-F, -F}, {c, -F}, {c, F}, {-F, F}};
        double area = 0;
        const auto film = froth::clipDisk(poly, rho, 1e-3 * rho, area);
        ASSERT_GT(film.size(), 3u) << far;
        for (const auto& q : film)
        {
            EXPECT_LE(std::hypot(q.x, q.y), rho * (1 + 1e-6)) << far; // round-off ~ far * eps
            EXPECT_LE(q.x, c + 1e-6 * rho) << far;
        }
        const double theta = 2 * std::acos(c / rho);
        const double cap = 0.5 * rho * rho * (theta - std::sin(theta));
        EXPECT_NEAR(area, froth::pi * rho * rho - cap, 1e-9 * rho * rho) << far;
    }
}

// The sweep's atan2 against the library's: every octant, both axes, signed
// zeros, and magnitudes from 1e-300 to 1e300 (the sweep feeds it products of
// squared lengths).
TEST(Atan2Fast, WithinFourUlpsOfPiEverywhere)
{
    std::uint64_t state = 12345;
    auto u = [&state] {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return double(state >> 11) / double(1ull << 53) * 2.0 - 1.0;
    };
    double worst = 0.0;
    for (int k = 0; k < 200000; ++k)
    {
        const double scale = std::pow(10.0, 600.0 * (0.5 + 0.5 * u()) - 300.0);
        const double y = u() * scale, x = u() * scale * (k % 3 == 0 ? 1e-9 : 1.0);
        worst = std::max(worst, std::abs(froth::atan2Fast(y, x) - std::atan2(y, x)));
    }
    EXPECT_LT(worst, 4 * 4.5e-16);
    for (double x : {-2.0, -1e-300, 1e-300, 3.0})
        for (double y : {-5.0, -0.0, 0.0, 7.0})
            EXPECT_NEAR(froth::atan2Fast(y, x), std::atan2(y, x), 1e-15) << y << " " << x;
    EXPECT_DOUBLE_EQ(froth::atan2Fast(1.0, 0.0), std::atan2(1.0, 0.0));
    EXPECT_DOUBLE_EQ(froth::atan2Fast(-1.0, 0.0), std::atan2(-1.0, 0.0));
}

// A vertex that owns more edges than a row holds continues in chained rows:
// every edge gets one slot, found again, listed once, flags kept apart.
TEST(EdgeTable, HighDegreeVerticesChainRows)
{
    froth::EdgeTable t;
    const int n = 200;
    t.reset(n);
    std::set<std::pair<int, int>> edges;
    for (int j = 1; j < n; ++j) edges.insert({0, j}); // vertex 0: 199 edges, 19 rows
    for (int s = 1; s + 3 < n; s += 2) edges.insert({s, s + 3});
    std::set<std::int64_t> slots;
    for (const auto& e : edges)
    {
        const std::int64_t a = t.slot(e.first, e.second);
        EXPECT_EQ(t.slot(e.second, e.first), a); // either order, same slot
        t.flags(a) = std::uint8_t(1 + (e.second % 7));
        slots.insert(a);
    }
    EXPECT_EQ(slots.size(), edges.size());
    std::set<std::pair<int, int>> listed;
    t.forEach([&](std::int32_t s, std::int32_t u, std::int64_t slot) {
        EXPECT_TRUE(listed.insert({s, u}).second);
        EXPECT_EQ(t.flags(slot), std::uint8_t(1 + (u % 7)));
    });
    EXPECT_EQ(listed, edges);
    EXPECT_GE(t.numSlots(), std::size_t(n * froth::EdgeTable::width));
}
