// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth — what one tetrahedron of the regular triangulation contributes.
//
// The kernels of the sweeps (PowerDiagramSweeps.cpp): a cell's orthocentre,
// its flags' frames (a, b, h) and the plane parts of its 24 flags.  The
// method is in PowerDiagramSweeps.cpp's header comment and GEOMETRY.md.
// Inline in a private header, so that the sweeps see their bodies.
#pragma once

#include <froth/BallGeometry.h>
#include <froth/CpuClones.h>

#include "Atan2.h"
#include "Triangulation.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace froth {
namespace cell {

using cgal::Cell_handle;
using cgal::Weighted_point;

// Edge e of a cell: vertices (i, j) and the other two (k, l).  Frame 0 of e
// lies in the facet opposite l (third vertex k), frame 1 in the facet opposite
// k (third vertex l).
constexpr int kEdge[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2},
                             {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};

// The edge of each pair of a cell's vertices (kEdgeOf[i][j] = kEdgeOf[j][i]).
constexpr int kEdgeOf[4][4] = {{-1, 0, 1, 2}, {0, -1, 3, 4}, {1, 3, -1, 5}, {2, 4, 5, -1}};

inline double sgn(double x) { return x > 0.0 ? 1.0 : -1.0; }

inline void cross(const double* a, const double* b, double* c)
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}
inline double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// A leg longer than this many ball radii is treated as infinite: the closed
// form's error is then O(1/kFar) relative, far below round-off of the rest.
constexpr double kFar = 1e13;

inline double legOrInf(double x, double r) { return std::abs(x) > kFar * r ? inf : std::abs(x); }

// The legs b, h (magnitudes) of a flag as the closed forms take them.  Only a
// leg far beyond the ball and the other leg is infinite: two far legs of a
// nearly flat cell keep their ratio, the angle atan2(h, b) of the piece's
// sector (both made infinite, every such piece was a quarter disk: films of
// 1.5 disks in nearly collinear sets).  A b far beyond h leaves a sliver of
// no size.  Comparable far legs are scaled down to kFar radii (no overflow).
inline void flagLegs(double& b, double& h, double r)
{
    const double lim = kFar * r;
    if (!(b > lim || h > lim)) return;
    if (h > kFar * std::max(r, b))
    {
        h = inf;
        if (b > lim) b = inf;
    }
    else if (b > kFar * std::max(r, h))
        h = 0.0;
    else if (b > lim && h > lim)
    {
        const double s = lim / std::min(b, h);
        b *= s;
        h *= s;
    }
}

// Everything one tetrahedron contributes, computed once.
struct CellGeometry
{
    double P[4][3];
    double w[4];
    double r[4];
    std::int32_t seq[4];
    double yv[4][3]; // c_c - x_v
    double pc;       // power of c_c
    double h[4];     // facet opposite l: signed distance of c_c, positive towards l
    double pt[4];    // facet opposite l: power of its orthocentre c_t, pc - h^2 (exact in a flat cell)
    double a[6][2];  // edge e: plane position from x_i (a[e][0]) and from x_j (a[e][1])
    double b[6][2];  // edge e, frame f
};

typedef CGAL::Exact_predicates_exact_constructions_kernel Exact;

// A lazy exact number's to_double is only as precise as its interval
// (CGAL refines it below 1e-5 relative only): ask for the exact value, so
// that the legs of a nearly flat cell come out right to the last bit.
inline double exactDouble(const Exact::FT& x)
{
    const std::pair<double, double> iv = CGAL::to_interval(x);
    if (iv.first == iv.second) return iv.first;
    const double mid = 0.5 * (iv.first + iv.second);
    if (iv.second - iv.first <= 4e-16 * std::abs(mid)) return mid; // within an ulp already
    return CGAL::to_double(CGAL::exact(x));
}

// Orthocentre of a tetrahedron relative to its vertex 0, in plain doubles.
// Returns false when the tetrahedron is nearly flat: then y is noise and the
// caller must derive the frames another way (flatFrames).
inline FROTH_CPU_CLONES bool orthocentre(const CellGeometry& g, double* y, double (&cr)[3][3], double& det)
{
    double d[3][3], q[3];
    for (int k = 0; k < 3; ++k)
    {
        for (int c = 0; c < 3; ++c) d[k][c] = g.P[k + 1][c] - g.P[0][c];
        q[k] = dot(d[k], d[k]) + (g.w[0] - g.w[k + 1]);
    }
    cross(d[1], d[2], cr[0]);
    cross(d[2], d[0], cr[1]);
    cross(d[0], d[1], cr[2]);
    det = dot(d[0], cr[0]);
    const double scale = std::sqrt(dot(d[0], d[0]) * dot(d[1], d[1]) * dot(d[2], d[2]));
    const double f = 0.5 / det;
    for (int c = 0; c < 3; ++c) y[c] = f * (q[0] * cr[0][c] + q[1] * cr[1][c] + q[2] * cr[2][c]);
    // Orthocentre error ~ 1e-16 / (det / scale) relative: 1e-11 at the
    // threshold; below it the frames come from flatFrames.
    return std::abs(det) > 1e-5 * scale;
}

inline bool orthocentre(const CellGeometry& g, double* y)
{
    double cr[3][3], det;
    return orthocentre(g, y, cr, det);
}

// Signed distance (dot(v, n) / |n|) with the sign decided exactly: in a
// nearly flat cell the frame vectors are differences of nearly equal
// quantities, and only the signs tell the pieces how to cancel.
inline double exactSignedDistance(const Exact::Vector_3& v, const Exact::Vector_3& n, const Exact::FT& orient)
{
    const Exact::FT d = (v * n) * orient;
    const int s = CGAL::sign(d);
    if (s == 0) return 0.0;
    const double mag = std::abs(exactDouble(v * n)) / std::sqrt(exactDouble(n * n));
    return s > 0 ? mag : -mag;
}

// The frames of a nearly flat cell with the exact kernel, each to the last
// bit.  Only where intervalFrames cannot certify them: a lazy number's
// exact value costs tens of microseconds, and a wall's bubbles make many
// cells nearly flat.
inline void exactFrames(CellGeometry& g)
{
    Exact::Point_3 P[4];
    Exact::Weighted_point_3 W[4];
    for (int v = 0; v < 4; ++v)
    {
        P[v] = Exact::Point_3(g.P[v][0], g.P[v][1], g.P[v][2]);
        W[v] = Exact::Weighted_point_3(P[v], g.w[v]);
    }
    const Exact::Point_3 C = Exact().construct_weighted_circumcenter_3_object()(W[0], W[1], W[2], W[3]);
    Exact::Vector_3 Y[4];
    for (int v = 0; v < 4; ++v)
    {
        Y[v] = C - P[v];
        for (int k = 0; k < 3; ++k) g.yv[v][k] = exactDouble(Y[v][k]);
    }
    g.pc = exactDouble(Y[0] * Y[0] - Exact::FT(g.w[0]));
    Exact::Vector_3 N[4];
    Exact::FT orientN[4];
    for (int l = 0; l < 4; ++l)
    {
        const int p = (l + 1) & 3, q = (l + 2) & 3, t = (l + 3) & 3;
        N[l] = CGAL::cross_product(P[q] - P[p], P[t] - P[p]);
        orientN[l] = Exact::FT(CGAL::sign(N[l] * (P[l] - P[p]))); // towards l
        g.h[l] = exactSignedDistance(Y[p], N[l], orientN[l]);
        // pc - h^2 would cancel: c_c is far from a flat cell, c_t is not.
        const Exact::Point_3 Ct = Exact().construct_weighted_circumcenter_3_object()(W[p], W[q], W[t]);
        g.pt[l] = exactDouble((Ct - P[p]) * (Ct - P[p]) - Exact::FT(g.w[p]));
    }
    for (int e = 0; e < 6; ++e)
    {
        const int i = kEdge[e][0], j = kEdge[e][1], k = kEdge[e][2], l = kEdge[e][3];
        const Exact::Vector_3 U = P[j] - P[i];
        const Exact::Vector_3 M0 = CGAL::cross_product(N[l], U), M1 = CGAL::cross_product(N[k], U);
        g.b[e][0] = exactSignedDistance(Y[i], M0, Exact::FT(CGAL::sign(M0 * (P[k] - P[i]))));
        g.b[e][1] = exactSignedDistance(Y[i], M1, Exact::FT(CGAL::sign(M1 * (P[l] - P[i]))));
    }
}

// Relative width up to which an interval certifies a frame quantity (of
// max(|x|, r) for lengths, of max(|x|, r^2) for powers, r the cell's
// smallest radius).  A leg off by 1e-10 of itself or of a radius moves a
// piece by about as much of the ball; the exact kernel's to_double stopped at
// 1e-5 (legs off by 2e-6 got 3e-8 of a ball wrong).  A wall's nearly
// coplanar cells have intervals far narrower than the tolerance.
constexpr double kFrameTolerance = 1e-10;

// The frames of a nearly flat cell (det < 1e-5 of its scale: slivers, every
// cell of a nearly coplanar set such as bubbles nucleated on a wall) in
// interval arithmetic, each quantity straight from the points with one
// division last: the orthocentre from the solve's numerator and determinant,
// c_t from its facet, b from the facet's power equalities (from the end
// nearer the third vertex, as in loadCell).  Returns false, leaving g partly
// written, where an interval is wider than kFrameTolerance or leaves a sign
// open; then exactFrames.
inline bool intervalFrames(CellGeometry& g)
{
    typedef CGAL::Interval_nt<false> I;
    CGAL::Protect_FPU_rounding<true> upward;
    const double r = std::min(std::min(g.r[0], g.r[1]), std::min(g.r[2], g.r[3])), r2 = r * r;
    bool ok = true;
    // Takes the midpoint of x where its width is within the tolerance of
    // max(|x|, scale) and its sign is certain.
    auto take = [&](const I& x, double scale) {
        const double lo = x.inf(), hi = x.sup(), mid = 0.5 * lo + 0.5 * hi;
        ok = ok && hi - lo <= kFrameTolerance * std::max(std::abs(mid), scale) && (lo > 0.0 || hi < 0.0);
        return mid;
    };
    // The same without the sign (a component of c_c - x_v).
    auto takeAny = [&](const I& x, double scale) {
        const double lo = x.inf(), hi = x.sup(), mid = 0.5 * lo + 0.5 * hi;
        ok = ok && hi - lo <= kFrameTolerance * std::max(std::abs(mid), scale);
        return mid;
    };
    auto sub = [&](int a, int b, I* out) {
        for (int c = 0; c < 3; ++c) out[c] = I(g.P[a][c]) - I(g.P[b][c]);
    };
    auto dotI = [](const I* a, const I* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
    auto crossI = [](const I* a, const I* b, I* c) {
        c[0] = a[1] * b[2] - a[2] * b[1];
        c[1] = a[2] * b[0] - a[0] * b[2];
        c[2] = a[0] * b[1] - a[1] * b[0];
    };
    I d[4][3], cr[3][3];
    for (int c = 0; c < 3; ++c) d[0][c] = I(0.0);
    for (int v = 1; v < 4; ++v) sub(v, 0, d[v]);
    crossI(d[2], d[3], cr[0]);
    crossI(d[3], d[1], cr[1]);
    crossI(d[1], d[2], cr[2]);
    const I twoDet = 2.0 * dotI(d[1], cr[0]);
    I q[3];
    for (int k = 0; k < 3; ++k) q[k] = dotI(d[k + 1], d[k + 1]) + (I(g.w[0]) - I(g.w[k + 1]));
    I Y[4][3];
    for (int c = 0; c < 3; ++c)
    {
        const I y = (q[0] * cr[0][c] + q[1] * cr[1][c] + q[2] * cr[2][c]) / twoDet;
        for (int v = 0; v < 4; ++v)
        {
            Y[v][c] = y - d[v][c];
            g.yv[v][c] = takeAny(Y[v][c], r);
        }
    }
    if (!ok) return false;
    g.pc = take(dotI(Y[0], Y[0]) - I(g.w[0]), r2);
    I normN[4]; // |normal of facet l|
    for (int l = 0; l < 4 && ok; ++l)
    {
        const int p = (l + 1) & 3, q2 = (l + 2) & 3, t = (l + 3) & 3;
        I A[3], B[3], N[3], El[3];
        sub(q2, p, A);
        sub(t, p, B);
        sub(l, p, El);
        crossI(A, B, N);
        const I nn = dotI(N, N), side = dotI(N, El);
        if (!(side.inf() > 0.0 || side.sup() < 0.0)) return false;
        normN[l] = CGAL::sqrt(nn);
        const I h = dotI(Y[p], N) / normN[l];
        g.h[l] = take(side.inf() > 0.0 ? h : -h, r);
        // c_t - x_p = al A + be B from the facet's power equalities.
        const I gAA = dotI(A, A), gBB = dotI(B, B), gAB = dotI(A, B);
        const I qa = 0.5 * (gAA + (I(g.w[p]) - I(g.w[q2]))), qb = 0.5 * (gBB + (I(g.w[p]) - I(g.w[t])));
        const I al = (qa * gBB - qb * gAB) / nn, be = (qb * gAA - qa * gAB) / nn;
        I Ct[3];
        for (int c = 0; c < 3; ++c) Ct[c] = al * A[c] + be * B[c];
        g.pt[l] = take(dotI(Ct, Ct) - I(g.w[p]), r2);
    }
    for (int e = 0; e < 6 && ok; ++e)
    {
        const int i = kEdge[e][0], j = kEdge[e][1], k = kEdge[e][2], l = kEdge[e][3];
        I D[3];
        sub(j, i, D);
        const I Lsq = dotI(D, D), L = CGAL::sqrt(Lsq);
        for (int f = 0; f < 2; ++f)
        {
            const int m = f == 0 ? k : l; // the frame's third vertex
            double dim[3], djm[3];
            for (int c = 0; c < 3; ++c)
            {
                dim[c] = g.P[m][c] - g.P[i][c];
                djm[c] = g.P[m][c] - g.P[j][c];
            }
            const bool fromI = dot(dim, dim) <= dot(djm, djm);
            const int o = fromI ? i : j, other = fromI ? j : i;
            I E[3], Do[3];
            sub(m, o, E);
            sub(other, o, Do);
            const I po = 0.5 * (Lsq + (I(g.w[o]) - I(g.w[other])));
            const I qm = 0.5 * (dotI(E, E) + (I(g.w[o]) - I(g.w[m])));
            g.b[e][f] = take((qm * Lsq - po * dotI(Do, E)) / (L * normN[f == 0 ? l : k]), r);
        }
    }
    return ok;
}

// The frames of a nearly flat cell: certified intervals, the exact kernel
// where they are not enough.
inline void flatFrames(CellGeometry& g)
{
    if (!intervalFrames(g)) exactFrames(g);
}

inline FROTH_CPU_CLONES void loadCell(Cell_handle c, const std::vector<double>& radius, CellGeometry& g)
{
    for (int v = 0; v < 4; ++v)
    {
        const Vertex_handle vh = c->vertex(v);
        const Weighted_point& wp = vh->point();
        g.P[v][0] = wp.x();
        g.P[v][1] = wp.y();
        g.P[v][2] = wp.z();
        g.w[v] = wp.weight();
        g.seq[v] = vh->info().seq;
        g.r[v] = radius[g.seq[v]];
    }
    double y[3], cr[3][3], det;
    const bool wellShaped = orthocentre(g, y, cr, det);
    double d[4][3]; // x_v - x_0
    for (int k = 0; k < 3; ++k)
    {
        d[0][k] = 0.0;
        for (int v = 1; v < 4; ++v) d[v][k] = g.P[v][k] - g.P[0][k];
    }
    for (int v = 0; v < 4; ++v)
        for (int k = 0; k < 3; ++k) g.yv[v][k] = y[k] - d[v][k];
    g.pc = dot(y, y) - g.w[0];

    // Facet normals are the orthocentre solve's cross products: facet l != 0
    // (through x_0) has d_{l+1} x d_{l+2}, which points towards l when det > 0;
    // facet 0 has their sum, pointing away from x_0 when det > 0.
    double invN[4]; // 1 / |normal| = 1 / (twice the facet's area)
    {
        double n0[3];
        for (int k = 0; k < 3; ++k) n0[k] = cr[0][k] + cr[1][k] + cr[2][k];
        const double s = det > 0.0 ? 1.0 : -1.0;
        invN[0] = 1.0 / std::sqrt(dot(n0, n0));
        g.h[0] = -s * dot(g.yv[1], n0) * invN[0];
        for (int l = 1; l < 4; ++l)
        {
            invN[l] = 1.0 / std::sqrt(dot(cr[l - 1], cr[l - 1]));
            g.h[l] = s * dot(y, cr[l - 1]) * invN[l];
        }
        for (int l = 0; l < 4; ++l) g.pt[l] = g.pc - g.h[l] * g.h[l];
    }
    // b: with D = x_j - x_i, E = x_k - x_i and c_t - x_i = a u + b m in the
    // facet (u = D/|D|, m towards x_k), equal power to i and k gives
    // a (u.E) + b |D x E| / |D| = (|E|^2 + w_i - w_k) / 2, and |D x E| is the
    // facet's normal length: no frame vectors needed.
    // Edge vectors from the points: x_j - x_i is exact for nearly coincident
    // centres, (x_j - x_0) - (x_i - x_0) may round to 0 (then 1/L is inf and
    // a NaN).  Edge e's vector runs from kEdge[e][0] to kEdge[e][1]; the
    // edges at x_0 are d.
    double ev[6][3];
    for (int c3 = 0; c3 < 3; ++c3)
    {
        ev[0][c3] = d[1][c3];
        ev[1][c3] = d[2][c3];
        ev[2][c3] = d[3][c3];
        ev[3][c3] = g.P[2][c3] - g.P[1][c3];
        ev[4][c3] = g.P[3][c3] - g.P[1][c3];
        ev[5][c3] = g.P[3][c3] - g.P[2][c3];
    }
    // (x_j - x_i) . (x_k - x_i)
    auto dotDiff = [&](int i, int j, int k) {
        const int eij = kEdgeOf[i][j], eik = kEdgeOf[i][k];
        const double s = (i < j) == (i < k) ? 1.0 : -1.0;
        return s * dot(ev[eij], ev[eik]);
    };
    double L2[4][4];
    for (int e = 0; e < 6; ++e) L2[kEdge[e][0]][kEdge[e][1]] = L2[kEdge[e][1]][kEdge[e][0]] = dot(ev[e], ev[e]);
    // Unrolled: the vertex indices, and dotDiff's edges and signs, become
    // constants.
#pragma GCC unroll 6
    for (int e = 0; e < 6; ++e)
    {
        const int i = kEdge[e][0], j = kEdge[e][1], k = kEdge[e][2], l = kEdge[e][3];
        const double Lsq = L2[i][j], L = std::sqrt(Lsq), invL = 1.0 / L;
        // Weights first: w_i - w_j is exact for nearly equal radii, while
        // Lsq + w_i would lose all of Lsq for centres 1e-8 radii apart.
        const double p = 0.5 * (Lsq + (g.w[i] - g.w[j]));
        g.a[e][0] = p * invL;
        g.a[e][1] = L - g.a[e][0];
        // Also for an empty lens (no piece of either ball reaches the face):
        // b's sign says whether the edge is attached, and a lens that round-off
        // empties here may not be empty where the contacts are emitted (a
        // tangency).
        // Frame 0 lies in the facet opposite l (third vertex k), frame 1 in
        // the facet opposite k (third vertex l).
        const double qk = 0.5 * (L2[i][k] + (g.w[i] - g.w[k])), ql = 0.5 * (L2[i][l] + (g.w[i] - g.w[l]));
        g.b[e][0] = (qk * Lsq - p * dotDiff(i, j, k)) * invL * invN[l];
        g.b[e][1] = (ql * Lsq - p * dotDiff(i, j, l)) * invL * invN[k];
    }
    // From x_i the two terms of b cancel where the third vertex is next to
    // x_j (nearly coincident centres): there from x_j, where they are small
    // (b is the same from either end: the distance of c_t from the line).
    // One test per cell for the common case, a cell without such a pair.
    double l2min = L2[0][1], l2max = L2[0][1];
    for (int e = 1; e < 6; ++e)
    {
        l2min = std::min(l2min, L2[kEdge[e][0]][kEdge[e][1]]);
        l2max = std::max(l2max, L2[kEdge[e][0]][kEdge[e][1]]);
    }
    if (l2min < 1e-4 * l2max)
        for (int e = 0; e < 6; ++e)
        {
            const int i = kEdge[e][0], j = kEdge[e][1], k = kEdge[e][2], l = kEdge[e][3];
            const double Lsq = L2[i][j], invL = 1.0 / std::sqrt(Lsq);
            const double pj = 0.5 * (Lsq + (g.w[j] - g.w[i]));
            if (L2[j][k] < 1e-4 * L2[i][k])
                g.b[e][0] = (0.5 * (L2[j][k] + (g.w[j] - g.w[k])) * Lsq - pj * dotDiff(j, i, k)) * invL * invN[l];
            if (L2[j][l] < 1e-4 * L2[i][l])
                g.b[e][1] = (0.5 * (L2[j][l] + (g.w[j] - g.w[l])) * Lsq - pj * dotDiff(j, i, l)) * invL * invN[k];
        }
    if (!wellShaped) flatFrames(g);
}

inline bool cellInK(const CellGeometry& g) { return g.pc <= 0.0; }

inline bool facetCandidate(const CellGeometry& g, int l) { return g.h[l] >= 0.0 && g.pt[l] <= 0.0; }

// Legs so long that the closed forms would lose precision: such (nearly flat)
// cells take the general path, which treats them as infinite.
inline bool farLegs(const CellGeometry& g)
{
    const double rmax = std::max(std::max(g.r[0], g.r[1]), std::max(g.r[2], g.r[3]));
    const double lim = kFar * rmax;
    for (int l = 0; l < 4; ++l)
        if (std::abs(g.h[l]) > lim) return true;
    for (int e = 0; e < 6; ++e)
        if (std::abs(g.b[e][0]) > lim || std::abs(g.b[e][1]) > lim) return true;
    return false;
}

// A sum of angles kept as a product of complex numbers, so that one atan2
// serves many terms.  Valid while the true sum stays in (-pi, pi].  Used for
// at most four factors, each of size O(length^2): no rescaling needed for
// lengths between 1e-35 and 1e35.
struct AngleSum
{
    double x = 1.0, y = 0.0;
    void add(double cx, double cy) // adds atan2(cy, cx)
    {
        if (cx == 0.0 && cy == 0.0) return; // a flat piece: no angle
        const double nx = x * cx - y * cy;
        y = x * cy + y * cx;
        x = nx;
    }
    double angle() const { return (y == 0.0 && x > 0.0) ? 0.0 : atan2Fast(y, x); }
};

// A sum of many angles, each in [-pi/4, pi/4], kept as a running complex
// product over a whole sweep (one atan2 per bubble instead of one per four
// terms).  The product's argument moves by at most pi/4 per factor, so a
// sign change of y with x < 0 is a crossing of the negative real axis: it is
// counted, and the total is atan2 + 2 pi * wind.  The modulus is rescaled
// when it leaves [1e-150, 1e150] (factors are O(length^2)).
struct AngleProduct
{
    double x = 1.0, y = 0.0;
    std::int32_t wind = 0;
    void add(double cx, double cy)
    {
        if (cx == 0.0 && cy == 0.0) return; // a flat piece: no angle
        const bool up = y >= 0.0;
        const double nx = x * cx - y * cy;
        y = x * cy + y * cx;
        x = nx;
        if ((y >= 0.0) != up && x < 0.0) wind += up ? 1 : -1;
        const double m = std::abs(x) + std::abs(y);
        if (!(m > 1e-150 && m < 1e150))
        {
            x /= m;
            y /= m;
        }
    }
    double angle() const { return std::atan2(y + 0.0, x) + 2.0 * pi * wind; } // + 0.0: no -pi from y = -0
};

// Plane parts of the 24 flags of a bounded cell, summed per vertex:
//   plane(flag) = (|a| A(T∩D) - r^3 Ω(T∩D)) / 3,  signed by sign(a b h).
// Shared pieces are computed once: the disk angle psi of a frame belongs to
// the edge (same disk for both end points); solid angles go into each
// bubble's running complex product (AngleProduct: one atan2 per bubble and
// sweep), their r^3/3 factor applied once at the end of the sweep.
inline FROTH_CPU_CLONES void cellVolumesFast(const CellGeometry& g, bool K, std::vector<double>& acc, std::vector<AngleProduct>& halfOmega)
{
    double R3[4];
    // |c_c - x_v| from the vector itself: pc + w_v cancels where c_c is near
    // x_v (a cell of nearly coincident centres).
    for (int v = 0; v < 4; ++v) R3[v] = std::sqrt(dot(g.yv[v], g.yv[v]));
    double R2c[4][4] = {{-1, -1, -1, -1}, {-1, -1, -1, -1}, {-1, -1, -1, -1}, {-1, -1, -1, -1}};
    double sum[4] = {0.0, 0.0, 0.0, 0.0};
    AngleProduct* omega[4]; // per vertex: Σ sign * Ω/2, over the whole sweep
    for (int v = 0; v < 4; ++v) omega[v] = &halfOmega[g.seq[v]];

    for (int e = 0; e < 6; ++e)
    {
        const int vi[2] = {kEdge[e][0], kEdge[e][1]};
        const double hh[2] = {g.h[kEdge[e][3]], g.h[kEdge[e][2]]};
        if (K)
        {
            // All pieces inside the ball: abh/6 each, and the full Ω(T).
            for (int side = 0; side < 2; ++side)
            {
                const int v = vi[side];
                const double a = g.a[e][side], aa = std::abs(a);
                sum[v] += a * (g.b[e][0] * hh[0] + g.b[e][1] * hh[1]) / 6.0;
                for (int f = 0; f < 2; ++f)
                {
                    const double bb = std::abs(g.b[e][f]), h = std::abs(hh[f]);
                    // |c_t - x_v|, shared by the two edges of t at v.
                    const int t = kEdge[e][f == 0 ? 3 : 2];
                    if (R2c[v][t] < 0.0)
                    {
                        // R2^2 = R3^2 - h^2 cancels where c_t is much nearer x_v
                        // than c_c (a triangle of nearly coincident centres):
                        // there a^2 + b^2, the sum of the flag's own legs.
                        double R2sq = R3[v] * R3[v] - h * h;
                        if (R2sq < 1e-3 * R3[v] * R3[v]) R2sq = a * a + bb * bb;
                        R2c[v][t] = std::sqrt(R2sq);
                    }
                    const double R2 = R2c[v][t], R2sq = R2 * R2;
                    const double sgnf = sgn(a) * sgn(g.b[e][f]) * sgn(hh[f]);
                    omega[v]->add(R2 * R3[v] + aa * R3[v] + aa * R2 + R2sq, sgnf * bb * h);
                }
            }
            continue;
        }
        const double ai = g.a[e][0];
        const double rho2 = g.r[vi[0]] * g.r[vi[0]] - ai * ai;
        if (rho2 <= 0.0) continue; // lens empty: the ball never reaches this face
        AngleSum psi;              // Σ sign * disk angle inside the face, both frames
        double lin = 0.0;          // Σ sign * straight-edged film pieces
        for (int f = 0; f < 2; ++f)
        {
            const double bb = std::abs(g.b[e][f]), h = std::abs(hh[f]);
            if (bb == 0.0 || h == 0.0) continue;
            const double sf = sgn(g.b[e][f]) * sgn(hh[f]);
            if (rho2 <= bb * bb)
            {
                psi.add(bb, sf * h); // sector of angle atan2(h, b)
                continue;
            }
            // The circle crosses the far leg at distance s (c_c is outside
            // the ball: s < h up to round-off).
            const double sq = std::min(std::sqrt(rho2 - bb * bb), h);
            psi.add(bb * bb + sq * h, sf * bb * (h - sq));
            lin += sf * 0.5 * bb * sq;
            for (int side = 0; side < 2; ++side)
            {
                const int v = vi[side];
                const double a = g.a[e][side], aa = std::abs(a), r = g.r[v];
                const double R2sq = a * a + bb * bb, R2 = std::sqrt(R2sq);
                omega[v]->add(R2 * r + aa * r + aa * R2 + R2sq, sgn(a) * sf * bb * sq);
            }
        }
        const double Psi = psi.angle();
        const double A = 0.5 * rho2 * Psi + lin; // this cell's share of the film
        for (int side = 0; side < 2; ++side)
        {
            const int v = vi[side];
            const double a = g.a[e][side], aa = std::abs(a), r = g.r[v];
            sum[v] += sgn(a) * (aa * A - r * r * (r - aa) * Psi) / 3.0;
        }
    }
    for (int v = 0; v < 4; ++v) acc[g.seq[v]] += sum[v];
}

} // namespace cell
} // namespace froth
