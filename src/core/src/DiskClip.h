// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth — a disk clipped by a convex polygon, in the plane of a film.
//
// The film of a contact is its power face (a convex polygon) inside the lens,
// i.e. inside the disk of radius rho about the foot point c_e.  Coordinates
// here are relative to the disk centre.  The boundary of the result is a
// sequence of straight pieces (parts of polygon edges) and circular arcs.
#pragma once

#include <cmath>
#include <vector>

#include "froth/Constants.h"

namespace froth {

struct Point2
{
    double x, y;
};

/// Boundary of (disk ∩ convex polygon), counter-clockwise, arcs tessellated
/// so that no chord's sagitta exceeds `tol`.  `area` gets the exact area
/// (straight pieces by the shoelace formula, arcs as circular sectors), so
/// it does not depend on the tessellation.
inline std::vector<Point2> clipDisk(std::vector<Point2> poly, double rho, double tol, double& area)
{
    area = 0.0;
    std::vector<Point2> out;
    const std::size_t n = poly.size();
    if (n < 3 || !(rho > 0.0)) return out;
    double signedArea = 0.0;
    for (std::size_t k = 0; k < n; ++k)
    {
        const Point2 &p = poly[k], &q = poly[(k + 1) % n];
        signedArea += p.x * q.y - p.y * q.x;
    }
    if (signedArea < 0.0)
        for (std::size_t k = 0; k < n / 2; ++k) std::swap(poly[k], poly[n - 1 - k]);

    const double r2 = rho * rho;
    // Angular step with sagitta rho (1 - cos(step/2)) = tol.
    const double step = (tol > 0.0 && tol < rho) ? 2.0 * std::acos(1.0 - tol / rho) : pi / 8.0;
    auto arc = [&](double a0, double a1) { // counter-clockwise from a0 to a1, endpoints excluded
        double span = a1 - a0;
        while (span < 0.0) span += 2.0 * pi;
        if (span > 2.0 * pi - 1e-12 && a1 != a0 + 2.0 * pi) span = 0.0; // touching, not wrapping
        area += 0.5 * r2 * span;
        const int m = std::max(1, int(std::ceil(span / std::min(step, pi / 8.0))));
        for (int k = 1; k < m; ++k)
        {
            const double a = a0 + span * k / m;
            out.push_back({rho * std::cos(a), rho * std::sin(a)});
        }
    };

    // Inside pieces of every edge, in order: [t0, t1] of p + t (q - p).
    struct Piece
    {
        Point2 a, b;
        bool startsOnCircle, endsOnCircle;
    };
    std::vector<Piece> pieces;
    bool centreInside = true;
    for (std::size_t k = 0; k < n; ++k)
    {
        const Point2 p = poly[k], q = poly[(k + 1) % n];
        const double dx = q.x - p.x, dy = q.y - p.y;
        if (p.x * dy - p.y * dx < 0.0) centreInside = false; // centre right of the edge
        const double A = dx * dx + dy * dy;
        if (A == 0.0) continue;
        // Through the foot m of the perpendicular from the centre, not the
        // quadratic's B^2 - AC: the polygon's closing vertices can lie 1e6
        // radii away (a nearly flat cell's orthocentre), where B^2 - AC
        // cancels to noise and put film points metres off.
        const double tm = -(p.x * dx + p.y * dy) / A;
        const Point2 m{p.x + tm * dx, p.y + tm * dy};
        const double h2 = r2 - (m.x * m.x + m.y * m.y);
        if (h2 <= 0.0) continue;
        const double s = std::sqrt(h2 / A);
        const double t0 = tm - s, t1 = tm + s;
        const double lo = std::max(t0, 0.0), hi = std::min(t1, 1.0);
        if (!(lo < hi)) continue;
        const Point2 a = lo > 0.0 ? Point2{m.x + (lo - tm) * dx, m.y + (lo - tm) * dy} : p;
        const Point2 b = hi < 1.0 ? Point2{m.x + (hi - tm) * dx, m.y + (hi - tm) * dy} : q;
        pieces.push_back({a, b, t0 > 0.0, t1 < 1.0});
    }
    if (pieces.empty())
    {
        if (!centreInside) return out; // disjoint (cannot happen for a contact)
        arc(0.0, 2.0 * pi);
        out.insert(out.begin(), {rho, 0.0});
        return out;
    }
    for (std::size_t k = 0; k < pieces.size(); ++k)
    {
        const Piece& pc = pieces[k];
        out.push_back(pc.a);
        area += 0.5 * (pc.a.x * pc.b.y - pc.a.y * pc.b.x);
        const Piece& next = pieces[(k + 1) % pieces.size()];
        if (pc.endsOnCircle)
        {
            out.push_back(pc.b);
            // Around the circle to where the next piece enters.
            arc(std::atan2(pc.b.y, pc.b.x), std::atan2(next.a.y, next.a.x));
        }
    }
    return out;
}

} // namespace froth
