// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// PowerDiagram on nearly coincident centres (1 ulp to 1e-7 radii apart),
// where the sweep's closed forms take differences of nearly equal numbers.
// One test per way that went wrong (NaN or volumes off by up to the whole
// ball, found by frothFuzz's nearCoincident sets), each against a closed
// form or an invariant: a copy of a ball moved by a hair splits its cell and
// leaves every other cell as it was.
#include <froth/BallGeometry.h>
#include <froth/Constants.h>
#include <froth/PowerDiagram.h>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace froth;
using Eigen::Vector3d;

namespace {

double ballVolume(double r) { return 4.0 / 3.0 * pi * r * r * r; }

std::vector<double> volumesOf(const std::vector<Vector3d>& x, const std::vector<double>& r)
{
    PowerDiagram pd;
    pd.build(x, r);
    pd.computeContactsAndVolumes();
    pd.computeFilmAreas();
    for (double v : pd.volumes()) EXPECT_TRUE(std::isfinite(v));
    for (double a : pd.filmAreas()) EXPECT_TRUE(std::isfinite(a));
    return pd.volumes();
}

// A ball and its copy `off` away, alone or with far balls that make the set
// three-dimensional: each keeps the ball minus the cap beyond the bisector.
void pairAlone(const Vector3d& off, bool threeD)
{
    std::vector<Vector3d> x = {Vector3d(0.3, 0.2, 0.1), Vector3d(0.3, 0.2, 0.1) + off};
    std::vector<double> r = {1.0, 1.0};
    if (threeD)
        for (const Vector3d& f : {Vector3d(9, 0, 0), Vector3d(0, 9, 0), Vector3d(0, 0, 9)})
        {
            x.push_back(f);
            r.push_back(1.0);
        }
    const std::vector<double> v = volumesOf(x, r);
    const double expected = ballVolume(1.0) - capVolume(1.0, 0.5 * off.norm());
    EXPECT_NEAR(v[0], expected, 1e-12) << "offset " << off.norm() << (threeD ? " (3D)" : " (1D)");
    EXPECT_NEAR(v[1], expected, 1e-12) << "offset " << off.norm() << (threeD ? " (3D)" : " (1D)");
}

} // namespace

// The power plane's position (d^2 + w_i - w_j) / 2d summed as (d^2 + w_i) - w_j
// lost d^2 entirely below 1e-8 radii: a = 0, x_i counted outside its own cell.
TEST(PowerDiagramNearCoincident, CopyOfABallSplitsItAtTheBisector)
{
    for (double d : {1e-7, 1e-10, 1e-13, 1e-15})
        for (bool threeD : {false, true}) pairAlone(d * Vector3d(0.48, -0.6, 0.64), threeD);
}

// Three copies of a ball within 1e-10 of each other, and a bigger ball whose
// power plane passes 1e-7 from them: the cell of the four has its
// orthocentre 1e-7 from the copies, where |c_c - x_v|^2 = pow(c_c) + w_v
// cancelled (solid angles off by up to pi/4).  The copies share the half
// ball by the angles of their triangle: a copy gets pi minus its angle.
TEST(PowerDiagramNearCoincident, ThreeCopiesShareTheHalfBallByTheirAngles)
{
    const double s = 1e-10, d = 1.2, a = 1e-7;
    const Vector3d t[3] = {Vector3d(0, 0, 0), Vector3d(s, 0, 0), Vector3d(0.3 * s, 0.8 * s, 0)};
    std::vector<Vector3d> x = {t[0], t[1], t[2], Vector3d(0, 0, d)};
    // (d^2 + 1 - rB^2) / 2d = a: the plane of the copies and B is at height a.
    std::vector<double> r = {1.0, 1.0, 1.0, std::sqrt(1.0 + d * d - 2.0 * a * d)};
    const std::vector<double> v = volumesOf(x, r);
    const double merged = ballVolume(1.0) - capVolume(1.0, a);
    for (int k = 0; k < 3; ++k)
    {
        const Vector3d p = t[(k + 1) % 3] - t[k], q = t[(k + 2) % 3] - t[k];
        const double angle = std::acos(p.dot(q) / (p.norm() * q.norm()));
        EXPECT_NEAR(v[k], (pi - angle) / (2.0 * pi) * merged, 1e-6 * merged) << "copy " << k;
    }
}

// A copy one ulp away among other balls: the cells that hold both and a far
// vertex 0 took the tiny edge as (x_j - x_0) - (x_i - x_0), which rounds to
// 0 (then a = 0 * inf: NaN volumes); and its b was a difference of two
// terms that agree to the last bits (volumes off by a tenth of the ball).
// The two copies share the cell of the ball alone; the others' cells stay.
TEST(PowerDiagramNearCoincident, CopyOneUlpAwayKeepsTheOtherCells)
{
    const std::vector<Vector3d> base = {Vector3d(0.21, 0.17, 0.43),  Vector3d(1.7, 0.4, 0.3),   Vector3d(-0.9, 1.3, 0.2),
                                        Vector3d(0.1, -1.2, 1.1),    Vector3d(0.5, 0.6, -1.4),  Vector3d(-1.1, -0.7, -0.6),
                                        Vector3d(1.2, 1.5, 1.6),     Vector3d(-0.3, 0.2, 1.9)};
    const std::vector<double> rBase = {1.1, 0.9, 1.3, 1.0, 1.2, 0.8, 1.4, 0.7};
    const std::vector<double> alone = volumesOf(base, rBase);
    for (int c = 0; c < 3; ++c)
        for (int ulps : {1, 3, 1000})
        {
            std::vector<Vector3d> x = base;
            std::vector<double> r = rBase;
            Vector3d copy = base[0];
            for (int u = 0; u < ulps; ++u) copy[c] = std::nextafter(copy[c], 10.0);
            x.push_back(copy);
            r.push_back(rBase[0]);
            const std::vector<double> v = volumesOf(x, r);
            const double tol = 1e-9 * ballVolume(1.4);
            EXPECT_NEAR(v[0] + v.back(), alone[0], tol) << "axis " << c << ", " << ulps << " ulps";
            EXPECT_GE(v[0], 0.0);
            EXPECT_GE(v.back(), 0.0);
            for (std::size_t i = 1; i < base.size(); ++i)
                EXPECT_NEAR(v[i], alone[i], tol) << "bubble " << i << ", axis " << c << ", " << ulps << " ulps";
        }
}

// Balls on a tilted line, which rounding makes a needle of slivers (dimension
// 3, every power face unbounded, the cells' orthocentres 1e14 radii away):
// two far legs were both taken as infinite, every piece a quarter disk, and
// films came out 1.5 lens disks.  Each film is its whole lens disk here (only
// neighbours overlap), each volume the ball less its caps.
TEST(PowerDiagramNearCoincident, BallsOnATiltedLineHaveWholeLensFilms)
{
    const double r = 1.0, step = 1.5, a = 0.5 * step;
    const double disk = pi * (r * r - a * a), cap = capVolume(r, a);
    int threeD = 0;
    for (const Vector3d& dir : {Vector3d(1, 2, 3), Vector3d(-0.3, 0.7, 0.2), Vector3d(0.9, -0.1, 0.4)})
    {
        const Vector3d u = dir.normalized(), o(0.7, -2.1, 3.3);
        std::vector<Vector3d> x;
        std::vector<double> rr;
        for (int k = 0; k < 24; ++k)
        {
            x.push_back(o + (k * step) * u);
            rr.push_back(r);
        }
        PowerDiagram pd;
        pd.build(x, rr);
        pd.computeContactsAndVolumes();
        pd.computeFilmAreas();
        threeD += pd.dimension() == 3;
        ASSERT_EQ(pd.contacts().size(), x.size() - 1);
        const FilmPolygons fp = pd.filmPolygons(1e-3);
        for (std::size_t k = 0; k < pd.contacts().size(); ++k)
        {
            EXPECT_EQ(pd.contacts()[k].j, pd.contacts()[k].i + 1);
            EXPECT_NEAR(pd.filmAreas()[k], disk, 1e-9 * disk) << "film " << pd.contacts()[k].i << " dimension " << pd.dimension();
            EXPECT_NEAR(fp.area[k], disk, 1e-9 * disk) << "polygon " << pd.contacts()[k].i << " dimension " << pd.dimension();
        }
        for (std::size_t k = 0; k < x.size(); ++k)
        {
            const double expected = ballVolume(r) - ((k == 0 || k + 1 == x.size()) ? 1.0 : 2.0) * cap;
            EXPECT_NEAR(pd.volumes()[k], expected, 1e-9 * ballVolume(r)) << "bubble " << k << " dimension " << pd.dimension();
        }
    }
    EXPECT_GT(threeD, 0); // the case this is about
}

// A square grid on a tilted plane (rounding makes it three-dimensional, its
// cells slivers): the film polygons were built from the cells' orthocentres,
// 1e14 radii away, and came out a quarter, half or none of the film.  Here
// every film is its whole lens disk (the face is 1.5 wide, the disk 1.32),
// polygon and area alike.
TEST(PowerDiagramNearCoincident, FilmPolygonsOfATiltedGridAreWholeDisks)
{
    const double r = 1.0, step = 1.5, a = 0.5 * step, disk = pi * (r * r - a * a);
    const Vector3d u = Vector3d(1, 2, 3).normalized(), v = u.cross(Vector3d(0.3, -0.5, 0.8)).normalized();
    std::vector<Vector3d> x;
    std::vector<double> rr;
    for (int p = 0; p < 6; ++p)
        for (int q = 0; q < 6; ++q)
        {
            x.push_back(Vector3d(0.7, -2.1, 3.3) + (p * step) * u + (q * step) * v);
            rr.push_back(r);
        }
    PowerDiagram pd;
    pd.build(x, rr);
    pd.computeContactsAndVolumes();
    pd.computeFilmAreas();
    const FilmPolygons fp = pd.filmPolygons(1e-3);
    ASSERT_EQ(pd.contacts().size(), 2u * 6u * 5u); // neighbours along the rows and columns only
    ASSERT_EQ(fp.area.size(), pd.contacts().size());
    for (std::size_t k = 0; k < pd.contacts().size(); ++k)
    {
        EXPECT_NEAR(pd.filmAreas()[k], disk, 1e-9 * disk) << "film " << k << " dimension " << pd.dimension();
        EXPECT_NEAR(fp.area[k], disk, 1e-9 * disk) << "polygon " << k << " dimension " << pd.dimension();
    }
}

// The same in dimension 2 (three balls, two of them one ulp apart): the
// in-plane normal of an edge towards its third vertex was dk - (dk.u) u
// from the far end, noise where the third vertex is next to the near one
// (films a fifteenth of the disk, volumes off by a fifth of the ball).
TEST(PowerDiagramNearCoincident, CopyOneUlpAwayInAPlane)
{
    const std::vector<Vector3d> base = {Vector3d(1.3448701275085346, 2.5818044782911302, 0.99198269302035014),
                                        Vector3d(0.051118118850607144, 0.2755632326895649, 1.1940240643905344)};
    const std::vector<double> rBase = {2.4011960748499677, 0.78267120373257848};
    const std::vector<double> alone = volumesOf(base, rBase);
    for (int c = 0; c < 3; ++c)
        for (int ulps : {1, 2, 50})
        {
            std::vector<Vector3d> x = base;
            std::vector<double> r = rBase;
            Vector3d copy = base[1];
            for (int u = 0; u < ulps; ++u) copy[c] = std::nextafter(copy[c], -10.0);
            x.push_back(copy);
            r.push_back(rBase[1]);
            PowerDiagram pd;
            pd.build(x, r);
            ASSERT_EQ(pd.dimension(), 2);
            const std::vector<double> v = volumesOf(x, r);
            const double tol = 1e-9 * ballVolume(rBase[0]);
            EXPECT_NEAR(v[1] + v[2], alone[1], tol) << "axis " << c << ", " << ulps << " ulps";
            EXPECT_NEAR(v[0], alone[0], tol) << "axis " << c << ", " << ulps << " ulps";
        }
}
