// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Closed forms of BallGeometry.h against tilings with known volumes and
// against direct quadrature.
#include <froth/BallGeometry.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace froth;

namespace {

double ballVolume(double r) { return 4.0 / 3.0 * pi * r * r * r; }

// vol(B(0,r) ∩ O(a,b,h)) by quadrature: O = {0 <= z/h <= y/b <= x/a <= 1};
// integrate the z-extent min(h y/b, sqrt(r^2-x^2-y^2)) over (x, y) with the
// midpoint rule.  The integrand is continuous with kinks, so the error is
// O(1/n^2) ~ 1e-7 relative at n = 2000, except where the sphere meets the
// integration domain: there sqrt(r^2 - x^2 - y^2) has an infinite slope and
// the error is O(n^-1.5) ~ 1e-5 relative.
double quadrature(double a, double b, double h, double r, int n = 2000)
{
    double sum = 0.0;
    const double dx = a / n;
    for (int ix = 0; ix < n; ++ix)
    {
        const double x = (ix + 0.5) * dx;
        const double ymax = b * x / a;
        const double dy = ymax / n;
        for (int iy = 0; iy < n; ++iy)
        {
            const double y = (iy + 0.5) * dy;
            const double s = r * r - x * x - y * y;
            if (s <= 0.0) continue;
            sum += std::min(h * y / b, std::sqrt(s)) * dx * dy;
        }
    }
    return sum;
}

} // namespace

TEST(BallGeometry, CapVolume)
{
    EXPECT_NEAR(capVolume(1.0, 0.0), 2.0 / 3.0 * pi, 1e-15);
    EXPECT_EQ(capVolume(1.0, 1.5), 0.0);
    EXPECT_NEAR(capVolume(2.0, -3.0), ballVolume(2.0), 1e-14);
}

// The cube [-c, c]^3 is 48 orthoschemes O(c, c, c) about its centre.
// r <= c: the ball; c < r <= sqrt2 c: ball minus six disjoint caps;
// r >= sqrt3 c: the cube.  Each exercises one branch; exact to round-off.
TEST(BallGeometry, CubeTilingClosedForms)
{
    const double c = 1.0;
    for (double r : {0.3, 0.999, 1.0})
    {
        EXPECT_NEAR(48.0 * orthoscheme<Part::Full>(c, c, c, r), ballVolume(r), 1e-13 * ballVolume(r)) << r;
        // The cones tile the sphere, so the plane parts carry no sphere term.
        EXPECT_NEAR(48.0 * orthoscheme<Part::Plane>(c, c, c, r), 0.0, 1e-13 * ballVolume(r)) << r;
    }
    for (double r : {1.0001, 1.2, 1.4142})
    {
        const double expect = ballVolume(r) - 6.0 * capVolume(r, c);
        EXPECT_NEAR(48.0 * orthoscheme<Part::Full>(c, c, c, r), expect, 1e-13 * expect) << r;
        EXPECT_NEAR(48.0 * orthoscheme<Part::Plane>(c, c, c, r), expect - ballVolume(r), 1e-13 * expect) << r;
        // Film: the face square [-c,c]^2 is 8 triangles; the disk of radius
        // sqrt(r^2-c^2) < c lies inside it.
        EXPECT_NEAR(8.0 * orthoscheme<Part::Film>(c, c, c, r), pi * (r * r - c * c), 1e-13) << r;
    }
    for (double r : {1.7321, 2.0, 5.0})
    {
        EXPECT_NEAR(48.0 * orthoscheme<Part::Full>(c, c, c, r), 8.0, 1e-13) << r;
        EXPECT_NEAR(8.0 * orthoscheme<Part::Film>(c, c, c, r), 4.0, 1e-13) << r;
    }
}

// The square prism |x|, |y| <= c, z free, is 16 orthoschemes O(c, c, inf)
// (8 triangles of the square, z >= 0 and z <= 0); a slab |x| <= c is 8
// quarter slabs O(c, inf, inf).
TEST(BallGeometry, InfiniteLegs)
{
    const double c = 1.0;
    for (double r : {0.5, 1.0, 1.3})
    {
        const double prism = ballVolume(r) - 4.0 * capVolume(r, c);
        EXPECT_NEAR(16.0 * orthoscheme<Part::Full>(c, c, inf, r), prism, 1e-13 * prism) << r;
        EXPECT_NEAR(16.0 * orthoscheme<Part::Plane>(c, c, inf, r), prism - ballVolume(r), 1e-13 * prism) << r;
        const double slab = ballVolume(r) - 2.0 * capVolume(r, c);
        EXPECT_NEAR(8.0 * orthoscheme<Part::Full>(c, inf, inf, r), slab, 1e-13 * slab) << r;
        EXPECT_NEAR(8.0 * orthoscheme<Part::Plane>(c, inf, inf, r), slab - ballVolume(r), 1e-13 * slab) << r;
    }
}

// The partial branch (circle crossing the far leg) has no tiling closed form;
// compare it, and every other branch, with quadrature (1e-5 relative: the
// midpoint rule's error at the sphere's edge, see quadrature()).
TEST(BallGeometry, AgainstQuadrature)
{
    const double cases[][4] = {
        {1.0, 1.0, 1.0, 1.6},  // partial (sqrt2 < r < sqrt3)
        {0.5, 2.0, 0.7, 1.0},  // sector
        {0.3, 0.4, 3.0, 0.8},  // partial, long h
        {1.0, 0.2, 0.1, 0.9},  // ball misses the face plane
        {0.2, 0.3, 0.4, 2.0},  // inside
        {0.01, 1.0, 1.0, 1.0}, // nearly flat
    };
    for (const auto& c : cases)
    {
        const double q = quadrature(c[0], c[1], c[2], c[3]);
        const double f = orthoscheme<Part::Full>(c[0], c[1], c[2], c[3]);
        EXPECT_NEAR(f, q, 1e-5 * q) << c[0] << " " << c[1] << " " << c[2] << " " << c[3];
        const OrthoschemeVolume o = orthoschemeVolume(c[0], c[1], c[2], c[3]);
        EXPECT_EQ(o.full, f);
    }
    // Degenerate legs give zero, never NaN.
    EXPECT_EQ(orthoscheme<Part::Full>(0.0, 1.0, 1.0, 1.0), 0.0);
    EXPECT_EQ(orthoscheme<Part::Plane>(1.0, 0.0, inf, 1.0), 0.0);
    EXPECT_EQ(orthoscheme<Part::Film>(1.0, 1.0, 0.0, 2.0), 0.0);
}

// Continuity across branch boundaries: the formulas meet where the circle
// passes through a vertex of the face triangle.
TEST(BallGeometry, BranchesAreContinuous)
{
    const double a = 0.6, b = 0.8, h = 0.5;
    const double rAtB = std::sqrt(a * a + b * b), rAtC = std::sqrt(a * a + b * b + h * h);
    for (double r : {a, rAtB, rAtC})
    {
        const double lo = orthoscheme<Part::Full>(a, b, h, r * (1 - 1e-12));
        const double hi = orthoscheme<Part::Full>(a, b, h, r * (1 + 1e-12));
        EXPECT_NEAR(lo, hi, 1e-10 * std::max(lo, 1e-3)) << r;
        const double plo = orthoscheme<Part::Plane>(a, b, h, r * (1 - 1e-12));
        const double phi = orthoscheme<Part::Plane>(a, b, h, r * (1 + 1e-12));
        EXPECT_NEAR(plo, phi, 1e-10) << r;
    }
}
