// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// foamSurface: clipped icospheres and films against closed forms (sphere and
// cap areas, the lens radius) and against the power diagram's exact volumes.
// Tolerances are the tessellation's: an icosphere of level L inscribed in
// its sphere falls short of the area by about 0.9 / 4^L relative.
#include <froth/BallGeometry.h>
#include <froth/FoamSurface.h>
#include <froth/PowerDiagram.h>
#include <froth/RandomFoam.h>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

using namespace froth;
using Eigen::Vector3d;

namespace {

FoamSurface surfaceOf(const std::vector<Vector3d>& x, const std::vector<double>& r, int level,
                      PowerDiagram* keep = nullptr)
{
    PowerDiagram local;
    PowerDiagram& pd = keep ? *keep : local;
    pd.build(x, r);
    pd.computeContactsAndVolumes();
    SurfaceOptions opt;
    opt.level = level;
    return foamSurface(pd, x, r, opt);
}

Vector3d point(const FoamSurface& s, std::int64_t p)
{
    const std::size_t k = std::size_t(s.index[std::size_t(p)]);
    return {s.xyz[3 * k], s.xyz[3 * k + 1], s.xyz[3 * k + 2]};
}

// Outer-surface area of each bubble.
std::vector<double> outerAreas(const FoamSurface& s, std::size_t n)
{
    std::vector<double> a(n, 0.0);
    for (std::size_t k = 0; k < s.numFaces(); ++k)
        if (!s.isFilm(k)) a[std::size_t(s.bubble[k])] += faceArea(s, k);
    return a;
}

// Volume enclosed by each bubble's faces (divergence theorem, origin at its
// centre): outer surfaces and films, a film counted outward for bubble[k]
// and inward for other[k].
std::vector<double> enclosedVolumes(const FoamSurface& s, const std::vector<Vector3d>& x)
{
    std::vector<double> v(x.size(), 0.0);
    auto add = [&](std::size_t k, std::int32_t b, double sign) {
        const std::int64_t first = s.offsets[k], end = s.offsets[k + 1];
        const Vector3d o = x[std::size_t(b)];
        for (std::int64_t p = first + 1; p + 1 < end; ++p)
            v[std::size_t(b)] += sign * (point(s, first) - o).dot((point(s, p) - o).cross(point(s, p + 1) - o)) / 6.0;
    };
    for (std::size_t k = 0; k < s.numFaces(); ++k)
    {
        add(k, s.bubble[k], 1.0);
        if (s.isFilm(k)) add(k, s.other[k], -1.0);
    }
    return v;
}

// Edges of the outer surface used once (its boundary) or more than twice.
std::pair<std::size_t, std::size_t> openAndOverused(const FoamSurface& s)
{
    std::map<std::pair<std::int32_t, std::int32_t>, int> uses;
    for (std::size_t k = 0; k < s.numFaces(); ++k)
    {
        if (s.isFilm(k)) continue;
        const std::int64_t b = s.offsets[k], e = s.offsets[k + 1];
        for (std::int64_t p = b; p < e; ++p)
        {
            const std::int32_t u = s.index[std::size_t(p)], w = s.index[std::size_t(p + 1 < e ? p + 1 : b)];
            ++uses[{std::min(u, w), std::max(u, w)}];
        }
    }
    std::size_t open = 0, over = 0;
    for (const auto& e : uses)
    {
        open += e.second == 1;
        over += e.second > 2;
    }
    return {open, over};
}

} // namespace

TEST(FoamSurface, IsolatedSphereIsAClosedIcosphere)
{
    const std::vector<Vector3d> x{{0.1, -0.2, 0.3}};
    const std::vector<double> r{2.0};
    double lastError = 1.0;
    for (int level = 0; level <= 5; ++level)
    {
        const FoamSurface s = surfaceOf(x, r, level);
        ASSERT_EQ(s.numFaces(), std::size_t(20) << (2 * level));
        for (std::size_t p = 0; p < s.numPoints(); ++p)
            EXPECT_NEAR((Vector3d(s.xyz[3 * p], s.xyz[3 * p + 1], s.xyz[3 * p + 2]) - x[0]).norm(), r[0], 1e-12);
        const auto edges = openAndOverused(s);
        EXPECT_EQ(edges.first, 0u);
        EXPECT_EQ(edges.second, 0u);
        const double error = 1.0 - outerAreas(s, 1)[0] / (4.0 * pi * r[0] * r[0]);
        EXPECT_GT(error, 0.0); // inscribed
        EXPECT_LT(error, 1.0 / double(1 << (2 * level)));
        EXPECT_LT(error, lastError);
        lastError = error;
        EXPECT_NEAR(enclosedVolumes(s, x)[0], 4.0 / 3.0 * pi * 8.0, 4.0 / 3.0 * pi * 8.0 * 1.5 / double(1 << (2 * level)));
    }
    EXPECT_LT(lastError, 1e-3);
}

TEST(FoamSurface, TwoEqualSpheresShareOneCircularFilm)
{
    // r = 1 at distance 1.2: the power plane halfway, lens radius 0.8.
    const double d = 1.2, a = 0.6, rho = 0.8;
    const std::vector<Vector3d> x{{0, 0, 0}, {d, 0, 0}};
    const std::vector<double> r{1.0, 1.0};
    const int level = 4;
    const FoamSurface s = surfaceOf(x, r, level);
    std::size_t films = 0;
    for (std::size_t k = 0; k < s.numFaces(); ++k)
    {
        if (!s.isFilm(k)) continue;
        ++films;
        EXPECT_EQ(s.bubble[k], 0);
        EXPECT_EQ(s.other[k], 1);
        for (std::int64_t p = s.offsets[k]; p < s.offsets[k + 1]; ++p)
        {
            const Vector3d q = point(s, p);
            EXPECT_NEAR(q.x(), a, 1e-12);
            EXPECT_NEAR(std::hypot(q.y(), q.z()), rho, 1e-12);
        }
        // Oriented from bubble 0 towards bubble 1.
        const Vector3d n = (point(s, s.offsets[k] + 1) - point(s, s.offsets[k]))
                               .cross(point(s, s.offsets[k] + 2) - point(s, s.offsets[k]));
        EXPECT_GT(n.x(), 0.0);
        EXPECT_NEAR(faceArea(s, k), pi * rho * rho, pi * rho * rho * 2e-3);
    }
    EXPECT_EQ(films, 1u);
    // Each outer surface: the sphere less the cap beyond the plane,
    // 2 pi r (r + a); its cut vertices lie on the lens circle.
    const std::vector<double> outer = outerAreas(s, 2);
    for (int b = 0; b < 2; ++b) EXPECT_NEAR(outer[b], 2.0 * pi * (1.0 + a), 2.0 * pi * (1.0 + a) * 1e-2);
    EXPECT_NEAR(outer[0], outer[1], 1e-12 * outer[0]);
    for (std::size_t k = 0; k < s.numFaces(); ++k)
    {
        if (s.isFilm(k)) continue;
        for (std::int64_t p = s.offsets[k]; p < s.offsets[k + 1]; ++p)
        {
            const Vector3d q = point(s, p);
            EXPECT_NEAR((q - x[std::size_t(s.bubble[k])]).norm(), 1.0, 1e-12);
            if (s.bubble[k] == 0) EXPECT_LE(q.x(), a + 1e-12);
            else EXPECT_GE(q.x(), a - 1e-12);
        }
    }
    // Each cap is open only along its lens circle.
    const auto edges = openAndOverused(s);
    EXPECT_EQ(edges.second, 0u);
    EXPECT_GT(edges.first, 0u);
    const std::vector<double> v = enclosedVolumes(s, x);
    PowerDiagram pd;
    surfaceOf(x, r, level, &pd);
    for (int b = 0; b < 2; ++b) EXPECT_NEAR(v[b], pd.volumes()[b], pd.volumes()[b] * 1e-2);
}

TEST(FoamSurface, EnclosedVolumesMatchThePowerCells)
{
    const RandomFoam f = makeRandomFoam(300, 7);
    std::vector<Vector3d> x(f.r.size());
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = {f.x[i], f.y[i], f.z[i]};
    PowerDiagram pd;
    const FoamSurface s = surfaceOf(x, f.r, 3, &pd);
    const std::vector<double> v = enclosedVolumes(s, x);
    double total = 0.0, exact = 0.0;
    std::vector<double> errors;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        total += v[i];
        exact += pd.volumes()[i];
        if (pd.volumes()[i] > 0.0) errors.push_back(std::abs(v[i] / pd.volumes()[i] - 1.0));
    }
    EXPECT_NEAR(total, exact, 5e-3 * exact);
    std::sort(errors.begin(), errors.end());
    EXPECT_LT(errors[errors.size() / 2], 1e-2); // median bubble
    EXPECT_LT(errors[errors.size() * 9 / 10], 3e-2);
    for (std::int32_t h : pd.hidden())
        for (std::size_t k = 0; k < s.numFaces(); ++k) EXPECT_NE(s.bubble[k], h);
}

TEST(FoamSurface, CapCornersLieOnTheirSphereAndPlanes)
{
    // Three overlapping bubbles: cut vertices on one power plane and, where
    // two cuts meet, on the line of two planes (the Plateau border).
    const std::vector<Vector3d> x{{0, 0, 0}, {1.2, 0, 0}, {0.6, 1.0, 0.1}};
    const std::vector<double> r{1.0, 0.9, 0.8};
    const FoamSurface s = surfaceOf(x, r, 3);
    auto power = [&](const Vector3d& q, std::size_t i) { return (q - x[i]).squaredNorm() - r[i] * r[i]; };
    for (std::size_t k = 0; k < s.numFaces(); ++k)
    {
        if (s.isFilm(k)) continue;
        const std::size_t i = std::size_t(s.bubble[k]);
        for (std::int64_t p = s.offsets[k]; p < s.offsets[k + 1]; ++p)
        {
            const Vector3d q = point(s, p);
            EXPECT_NEAR(power(q, i), 0.0, 1e-12);                           // on its sphere
            for (std::size_t j = 0; j < x.size(); ++j) EXPECT_GE(power(q, j), -1e-12); // outside the others
        }
    }
}

TEST(FoamSurface, SwallowedBubbleHasNoSurface)
{
    // The small ball lies inside the big one: its power cell is not empty
    // (far out on the right) but holds none of its ball.
    const std::vector<Vector3d> x{{0, 0, 0}, {0.2, 0, 0}};
    const std::vector<double> r{1.0, 0.3};
    PowerDiagram pd;
    const FoamSurface s = surfaceOf(x, r, 2, &pd);
    EXPECT_EQ(pd.volumes()[1], 0.0);
    EXPECT_EQ(s.numFaces(), 320u);
    for (std::size_t k = 0; k < s.numFaces(); ++k) EXPECT_EQ(s.bubble[k], 0);
}

TEST(FoamSurface, PerBubbleLevels)
{
    const std::vector<Vector3d> x{{0, 0, 0}, {10, 0, 0}};
    const std::vector<double> r{1.0, 1.0};
    PowerDiagram pd;
    pd.build(x, r);
    pd.computeContacts();
    SurfaceOptions opt;
    opt.levels = {1, 3};
    const FoamSurface s = foamSurface(pd, x, r, opt);
    std::size_t faces[2] = {0, 0};
    for (std::size_t k = 0; k < s.numFaces(); ++k) ++faces[s.bubble[k]];
    EXPECT_EQ(faces[0], 80u);
    EXPECT_EQ(faces[1], 1280u);
}

TEST(FoamSurface, BadInputThrows)
{
    const std::vector<Vector3d> x{{0, 0, 0}, {1, 0, 0}};
    const std::vector<double> r{1.0, 1.0};
    PowerDiagram pd;
    pd.build(x, r);
    pd.computeContacts();
    SurfaceOptions opt;
    opt.level = 7;
    EXPECT_THROW(foamSurface(pd, x, r, opt), std::invalid_argument);
    opt.level = -1;
    EXPECT_THROW(foamSurface(pd, x, r, opt), std::invalid_argument);
    opt.level = 2;
    opt.levels = {1};
    EXPECT_THROW(foamSurface(pd, x, r, opt), std::invalid_argument);
    opt.levels.clear();
    opt.filmTolerance = -1.0;
    EXPECT_THROW(foamSurface(pd, x, r, opt), std::invalid_argument);
    opt.filmTolerance = 0.0;
    EXPECT_THROW(foamSurface(pd, {x[0]}, {r[0]}, opt), std::invalid_argument);
    EXPECT_THROW(foamSurface(pd, x, {r[0]}, opt), std::invalid_argument);
}

TEST(FoamSurface, PlyHasTheDeclaredSize)
{
    const std::vector<Vector3d> x{{0, 0, 0}, {1.2, 0, 0}, {0.6, 1.0, 0}};
    const std::vector<double> r{1.0, 0.9, 0.8};
    const FoamSurface s = surfaceOf(x, r, 2);
    std::ostringstream os;
    writePly(os, s, {10, 11, 12});
    const std::string ply = os.str();
    const std::size_t end = ply.find("end_header\n");
    ASSERT_NE(end, std::string::npos);
    const std::string header = ply.substr(0, end);
    EXPECT_NE(header.find("element vertex " + std::to_string(s.numPoints()) + "\n"), std::string::npos);
    EXPECT_NE(header.find("element face " + std::to_string(s.numFaces()) + "\n"), std::string::npos);
    std::size_t bytes = 12 * s.numPoints();
    for (std::size_t k = 0; k < s.numFaces(); ++k) bytes += 1 + 4 * std::size_t(s.offsets[k + 1] - s.offsets[k]) + 9;
    EXPECT_EQ(ply.size(), end + 11 + bytes);
}
