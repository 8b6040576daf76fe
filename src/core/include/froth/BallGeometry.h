// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth — closed-form pieces of a ball cut by planes.
//
// The exact bubble volume vol(B_i ∩ P_i) is assembled from signed
// "orthoschemes": for a vertex x_i, an edge e = ij, a triangle t ⊃ e and a
// tetrahedron c ⊃ t of the regular triangulation, the points
//     x_i,  c_e (orthocentre of e),  c_t (of t),  c_c (of c)
// span a tetrahedron with three right angles in a row (legs a, b, h along
// the orthonormal frame u, m, n of the flag).  The power cell P_i is the signed
// sum of these pieces (signs: which side of each constraint the foot points
// lie), so the volume of B_i ∩ P_i is the signed sum of the closed forms below.
// A half-infinite leg (b or h = +inf) describes the unbounded pieces of hull
// cells and of triangulations of dimension < 3.
#pragma once

#include <cmath>
#include <limits>

#include "froth/Constants.h"

namespace froth {

constexpr double inf = std::numeric_limits<double>::infinity();

/// Volume of the cap of a ball of radius r cut off by a plane at signed
/// distance a from its centre (the part beyond the plane).
inline double capVolume(double r, double a)
{
    if (a >= r) return 0.0;
    if (a <= -r) return 4.0 / 3.0 * pi * r * r * r;
    const double h = r - a;
    return pi * h * h * (3.0 * r - h) / 3.0;
}

/// Volume and sphere-free part of the ball B(0, r) inside one orthoscheme
///     O(a, b, h) = { p : 0 <= p_z/h <= p_y/b <= p_x/a <= 1 },  a, b, h >= 0,
/// b and h possibly +inf (if b is inf, h must be inf too).
///
///   full  = vol(B ∩ O)
///   plane = full - r^3 Ω(O) / 3   (Ω: solid angle of O at the apex)
///   film  = area of (O ∩ plane x=a) inside the ball: the piece of the power
///           face that this flag contributes to the film.
///
/// Divergence theorem: full = (r^3 Ω(T\D) + a A(T∩D)) / 3, with T the face of
/// O in the plane x = a, D the disk of radius rho = sqrt(r^2 - a^2) about the
/// foot point and Ω(.) solid angles of cones over planar regions.  The
/// "plane" form drops the r^3 Ω(T) / 3 term; it is what a vertex with an
/// unbounded power cell sums (with r^3 4π/3 added once if x_i ∈ P_i), because
/// only then the cones over the faces do not tile the whole sphere.
struct OrthoschemeVolume
{
    double full = 0.0;
    double plane = 0.0;
    double film = 0.0;
};

namespace detail {

// Solid angle of the cone over the right triangle (a,0,0), (a,b,0), (a,b,h)
// seen from the origin (Van Oosterom–Strackee, divided through by a so that
// a -> 0 has the right limit).
inline double omegaRight(double a, double b, double h, double R2, double R2sq)
{
    if (std::isinf(h)) return 2.0 * std::atan2(b, R2 + a);
    const double R3 = std::sqrt(R2sq + h * h);
    return 2.0 * std::atan2(b * h, R2 * R3 + a * R3 + a * R2 + R2sq);
}

} // namespace detail

/// The three quantities of OrthoschemeVolume; `Part` selects which one is
/// computed so that hot loops pay only for what they use.
enum class Part { Full, Plane, Film };

template <Part P>
inline double orthoscheme(double a, double b, double h, double r)
{
    if (!(a > 0.0) || !(b > 0.0) || !(h > 0.0)) return 0.0; // flat piece
    const double r2 = r * r;
    const double r3 = r2 * r;
    const double rho2 = r2 - a * a;

    if (std::isinf(b))
    {
        // Quarter slab {0 <= x <= a, y >= 0, z >= 0}: Omega = pi/2.
        if (rho2 <= 0.0) return P == Part::Full ? pi * r3 / 6.0 : 0.0;
        if (P == Part::Film) return 0.25 * pi * rho2;
        const double full = 0.25 * pi * (r2 * a - a * a * a / 3.0);
        return P == Part::Full ? full : full - pi * r3 / 6.0;
    }

    const double R2sq = a * a + b * b;
    const bool hInf = std::isinf(h);

    if (rho2 <= 0.0)
    {
        // The ball does not reach the face plane: a pure cone of the sphere.
        if (P != Part::Full) return 0.0;
        return r3 * detail::omegaRight(a, b, h, std::sqrt(R2sq), R2sq) / 3.0;
    }

    const double k = 1.0 - a / r; // sector solid angle per radian
    if (rho2 <= b * b)
    {
        // The disk stays inside the angle at c_e: a circular sector.
        const double theta = hInf ? 0.5 * pi : std::atan2(h, b);
        const double A = 0.5 * rho2 * theta;
        if (P == Part::Film) return A;
        const double plane = (a * A - r3 * theta * k) / 3.0;
        if (P == Part::Plane) return plane;
        return plane + r3 * detail::omegaRight(a, b, h, std::sqrt(R2sq), R2sq) / 3.0;
    }

    if (!hInf && rho2 >= b * b + h * h)
    {
        // Whole orthoscheme inside the ball.
        if (P == Part::Film) return 0.5 * b * h;
        if (P == Part::Full) return a * b * h / 6.0;
        return a * b * h / 6.0 - r3 * detail::omegaRight(a, b, h, std::sqrt(R2sq), R2sq) / 3.0;
    }

    // The circle crosses the far leg at Q = (a, b, s), s < h.
    const double s = std::sqrt(rho2 - b * b);
    const double psi = hInf ? std::atan2(b, s) : std::atan2(b * (h - s), b * b + s * h);
    const double A = 0.5 * b * s + 0.5 * rho2 * psi;
    if (P == Part::Film) return A;
    const double omegaSector = psi * k;
    if (P == Part::Plane)
    {
        // Omega of the triangle (E, Tt, Q).
        const double R2 = std::sqrt(R2sq);
        const double omegaETQ = 2.0 * std::atan2(b * s, R2 * r + a * r + a * R2 + R2sq);
        return (a * A - r3 * (omegaETQ + omegaSector)) / 3.0;
    }
    // Omega of the triangle (E, Q, C).
    double omegaEQC;
    if (hInf)
        omegaEQC = 2.0 * std::atan2(b, r + a + s);
    else
    {
        const double R3 = std::sqrt(R2sq + h * h);
        omegaEQC = 2.0 * std::atan2(b * (h - s), r * R3 + a * R3 + a * r + R2sq + s * h);
    }
    return (r3 * (omegaEQC - omegaSector) + a * A) / 3.0;
}

inline OrthoschemeVolume orthoschemeVolume(double a, double b, double h, double r)
{
    OrthoschemeVolume o;
    o.full = orthoscheme<Part::Full>(a, b, h, r);
    o.plane = orthoscheme<Part::Plane>(a, b, h, r);
    o.film = orthoscheme<Part::Film>(a, b, h, r);
    return o;
}

} // namespace froth
