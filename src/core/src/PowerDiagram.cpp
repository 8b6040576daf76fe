// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth — power diagram, contacts, exact bubble volumes and films.
//
// Everything below is derived from one sweep over the finite tetrahedra of
// the regular triangulation.  For a cell c = (v0, v1, v2, v3) we compute its
// orthocentre c_c (the power vertex, equal power to its four weighted points)
// once, and from it, for every flag (vertex i, edge e = ij, facet t ⊃ e) the
// coordinates (a, b, h) of c_c - x_i in the flag's orthonormal frame
// (u along e, m in t towards its third vertex, n normal to t towards the
// fourth vertex of c):
//
//   a   position of the power plane of e (closed form (d^2 + w_i - w_j)/2d);
//   b   signed distance of c_t from the line of e: b < 0 <=> e is "attached"
//       by the third vertex (its orthocentre c_e leaves the power face);
//   h   signed distance of c_c from the plane of t: h < 0 <=> t is attached
//       by the fourth vertex.
//
// Alpha complex at alpha = 0 (contacts):
//   cell in K      <=> pow(c_c) <= 0;
//   triangle in K  <=> a coface cell is in K, or (unattached from both sides
//                      and pow(c_t) = pow(c_c) - h^2 <= 0);
//   edge in K      <=> a coface triangle (or cell) is in K, or (unattached and
//                      the lens is not empty: a^2 < r_i^2).
// Volumes: the signed orthoschemes (x_i, c_e, c_t, c_c) tile the power cell,
// so vol(B_i ∩ P_i) = Σ sign(a) sign(b) sign(h) vol(B_i ∩ orthoscheme), each a
// closed form (BallGeometry.h).  A cell in K lies inside the ball, and then
// the piece is just abh/6.
#include <froth/PowerDiagram.h>

#include <froth/BallGeometry.h>
#include <froth/CpuClones.h>

#include "Atan2.h"
#include "DiskClip.h"
#include "EdgeTable.h"
#include "Triangulation.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/spatial_sort.h>
#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>
#include <unordered_map>
#include <utility>

namespace froth {

namespace {

using cgal::Cell_handle;
using cgal::Rt;
using cgal::Vertex_handle;
using cgal::Weighted_point;

// Edge e of a cell: vertices (i, j) and the other two (k, l).  Frame 0 of e
// lies in the facet opposite l (third vertex k), frame 1 in the facet opposite
// k (third vertex l).
constexpr int kEdge[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2},
                             {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};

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

// Orthocentre of a tetrahedron relative to its vertex 0.  Plain doubles; the
// exact kernel only when the tetrahedron is nearly flat.
// Returns false when the tetrahedron is nearly flat: then y comes from the
// exact kernel and the caller must also derive the frames exactly.
FROTH_CPU_CLONES bool orthocentre(const CellGeometry& g, double* y, double (&cr)[3][3], double& det)
{
    double d[3][3], q[3];
    for (int k = 0; k < 3; ++k)
    {
        for (int c = 0; c < 3; ++c) d[k][c] = g.P[k + 1][c] - g.P[0][c];
        q[k] = dot(d[k], d[k]) - g.w[k + 1] + g.w[0];
    }
    cross(d[1], d[2], cr[0]);
    cross(d[2], d[0], cr[1]);
    cross(d[0], d[1], cr[2]);
    det = dot(d[0], cr[0]);
    const double scale = std::sqrt(dot(d[0], d[0]) * dot(d[1], d[1]) * dot(d[2], d[2]));
    // Orthocentre error ~ 1e-16 / (det / scale) relative: 1e-11 at the
    // threshold; below it the exact kernel (rare in random sets).
    if (std::abs(det) > 1e-5 * scale)
    {
        const double f = 0.5 / det;
        for (int c = 0; c < 3; ++c) y[c] = f * (q[0] * cr[0][c] + q[1] * cr[1][c] + q[2] * cr[2][c]);
        return true;
    }
    typedef CGAL::Exact_predicates_exact_constructions_kernel E;
    E::Weighted_point_3 p[4];
    for (int k = 0; k < 4; ++k)
        p[k] = E::Weighted_point_3(E::Point_3(g.P[k][0], g.P[k][1], g.P[k][2]), g.w[k]);
    const E::Point_3 c = E().construct_weighted_circumcenter_3_object()(p[0], p[1], p[2], p[3]);
    y[0] = CGAL::to_double(c.x() - p[0].x());
    y[1] = CGAL::to_double(c.y() - p[0].y());
    y[2] = CGAL::to_double(c.z() - p[0].z());
    return false;
}

bool orthocentre(const CellGeometry& g, double* y)
{
    double cr[3][3], det;
    return orthocentre(g, y, cr, det);
}

typedef CGAL::Exact_predicates_exact_constructions_kernel Exact;

// Signed distance (dot(v, n) / |n|) with the sign decided exactly: in a
// nearly flat cell the frame vectors are differences of nearly equal
// quantities, and only the signs tell the pieces how to cancel.
inline double exactSignedDistance(const Exact::Vector_3& v, const Exact::Vector_3& n, const Exact::FT& orient)
{
    const Exact::FT d = (v * n) * orient;
    const int s = CGAL::sign(d);
    if (s == 0) return 0.0;
    const double mag = std::abs(CGAL::to_double(v * n)) / std::sqrt(CGAL::to_double(n * n));
    return s > 0 ? mag : -mag;
}

// The frames of a nearly flat cell, with the exact kernel (rare: slivers;
// every cell of a "coplanar" set that rounding made three-dimensional).
void exactFrames(CellGeometry& g)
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
        for (int k = 0; k < 3; ++k) g.yv[v][k] = CGAL::to_double(Y[v][k]);
    }
    g.pc = CGAL::to_double(Y[0] * Y[0] - Exact::FT(g.w[0]));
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
        g.pt[l] = CGAL::to_double((Ct - P[p]) * (Ct - P[p]) - Exact::FT(g.w[p]));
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

FROTH_CPU_CLONES void loadCell(Cell_handle c, const std::vector<double>& radius, CellGeometry& g)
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
    auto dotDiff = [&](int i, int j, int k) { // (x_j - x_i) . (x_k - x_i)
        double s = 0.0;
        for (int c3 = 0; c3 < 3; ++c3) s += (d[j][c3] - d[i][c3]) * (d[k][c3] - d[i][c3]);
        return s;
    };
    double L2[4][4];
    for (int e = 0; e < 6; ++e)
    {
        const int i = kEdge[e][0], j = kEdge[e][1];
        L2[i][j] = L2[j][i] = dotDiff(i, j, j);
    }
    for (int e = 0; e < 6; ++e)
    {
        const int i = kEdge[e][0], j = kEdge[e][1], k = kEdge[e][2], l = kEdge[e][3];
        const double Lsq = L2[i][j], L = std::sqrt(Lsq), invL = 1.0 / L;
        const double p = 0.5 * (Lsq + g.w[i] - g.w[j]);
        g.a[e][0] = p * invL;
        g.a[e][1] = L - g.a[e][0];
        // Also for an empty lens (no piece of either ball reaches the face):
        // b's sign says whether the edge is attached, and a lens that round-off
        // empties here may not be empty where the contacts are emitted (a
        // tangency).
        // Frame 0 lies in the facet opposite l (third vertex k), frame 1 in
        // the facet opposite k (third vertex l).
        const double qk = 0.5 * (L2[i][k] + g.w[i] - g.w[k]), ql = 0.5 * (L2[i][l] + g.w[i] - g.w[l]);
        g.b[e][0] = (qk * Lsq - p * dotDiff(i, j, k)) * invL * invN[l];
        g.b[e][1] = (ql * Lsq - p * dotDiff(i, j, l)) * invL * invN[k];
    }
    if (!wellShaped) exactFrames(g);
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
FROTH_CPU_CLONES void cellVolumesFast(const CellGeometry& g, bool K, std::vector<double>& acc, std::vector<AngleProduct>& halfOmega)
{
    double R3[4];
    for (int v = 0; v < 4; ++v) R3[v] = std::sqrt(std::max(g.pc + g.w[v], 0.0)); // |c_c - x_v|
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
                    if (R2c[v][t] < 0.0) R2c[v][t] = std::sqrt(std::max(R3[v] * R3[v] - h * h, 0.0));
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

} // namespace

// What one thread of a sweep writes.
struct SweepOut
{
    EdgeTable* edges = nullptr;
    std::vector<double> acc;                    // volume sums by seq
    std::vector<AngleProduct> halfOmega;        // Σ sign * Ω/2 of the fast cells, by seq
    std::vector<std::int32_t> negA;             // planes behind x_i, by seq
    std::vector<std::pair<Cell_handle, int>> pending; // facets to settle after a threaded sweep
};

struct PowerDiagram::Impl
{
    Rt rt;
    std::size_t n = 0;
    std::vector<Vertex_handle> vertexOfSeq;
    std::vector<std::int32_t> idOfSeq; // bubble of each vertex (no pointer chase in the per-edge loops)
    std::vector<double> radius; // by seq
    std::vector<std::int32_t> hidden;
    std::vector<BubblePair> duplicates; // (hidden, kept)

    EdgeTable edges;
    std::vector<std::int32_t> slotContact; // slot -> contact index or -1
    bool haveContacts = false, haveVolumes = false, haveFilms = false;
    std::uint32_t sweeps = 0; // contact sweeps so far (parity marks visited cells)
    int threads = 1;          // threads of a sweep (1 or 2)
    bool inputOrder = false;  // seq in bubble order, not the vertex container's
    std::vector<Cell_handle> cells; // finite cells in vertex-memory order (dimension 3)
    std::vector<Cell_handle> infiniteCells; // cells on the infinite vertex (dimension 3)
    std::vector<std::int32_t> seqOfBubble;  // bubble -> seq, -1 if hidden
    bool built = false;
    std::size_t repairs = 0; // vertices the last update() reinserted
    int backoff = 0, wait = 0; // updates to rebuild straight away after a failed one
    // update()'s scratch, kept to avoid allocations per step
    std::vector<Weighted_point> oldPoints;
    std::vector<std::uint8_t> sentBack;
    std::vector<std::int32_t> moved;
    std::vector<Cell_handle> work;
    std::vector<std::int32_t> insertion; // the last sorted build's insertion order (bubble indices)
    int reuses = 0;                      // builds in that order since
    std::vector<BubblePair> contacts, weak;
    std::vector<double> volumes, films;

    void clearResults()
    {
        haveContacts = haveVolumes = haveFilms = false;
        contacts.clear();
        weak.clear();
        volumes.clear();
        films.clear();
        slotContact.clear();
    }

    template <bool Contacts, bool Volumes, bool Films>
    void sweep3();
    template <bool Contacts, bool Volumes, bool Films>
    void sweepRange(const Cell_handle* begin, const Cell_handle* end, std::uint32_t parity, bool threaded,
                    SweepOut& out);
    void collectCells(bool clearFlags);
    template <bool Contacts, bool Volumes, bool Films>
    void sweepLow();
    void hullWedges(std::vector<double>* acc, bool withFilms);
    void emitContacts();
    // Local regularity of a cell with its vertices at their current points:
    // `regular`, `inverted`, or the facet (0-3) that is not locally regular.
    static constexpr int regular = -2, inverted = -1;
    int failingFacet(Cell_handle c, bool once) const;
    void remap(std::size_t nBubbles, bool fresh);
    void findDuplicates(const double* x, const double* y, const double* z, const double* r);
    void finishVolumes(const std::vector<double>& acc, const std::vector<std::int32_t>& negA);

    template <bool Contacts, bool Volumes, bool Films>
    void run()
    {
        if (Contacts) edges.reset(vertexOfSeq.size());
        if (rt.dimension() == 3)
            sweep3<Contacts, Volumes, Films>();
        else
            sweepLow<Contacts, Volumes, Films>();
    }
};

// One pass over the finite cells (dimension 3).
template <bool Contacts, bool Volumes, bool Films>
FROTH_CPU_CLONES void PowerDiagram::Impl::sweepRange(const Cell_handle* begin, const Cell_handle* end, std::uint32_t parity,
                                    bool threaded, SweepOut& out)
{
    CellGeometry g;
    for (const Cell_handle* it = begin; it != end; ++it)
    {
        const Cell_handle c = *it;
        // The sweep is bound by cache misses on the cells' vertices, their
        // neighbours and the edge rows: ask for them a few cells ahead.
        if (end - it > 2)
        {
            const Cell_handle c2 = it[2];
            for (int v = 0; v < 4; ++v)
            {
                __builtin_prefetch(&*c2->vertex(v));
                if (Contacts) __builtin_prefetch(&c2->neighbor(v)->info());
            }
            if (end - it > 4) __builtin_prefetch(&*it[4]);
            if (Contacts)
            {
                const Cell_handle c1 = it[1];
                for (int v = 0; v < 4; ++v) out.edges->prefetch(c1->vertex(v)->info().seq);
            }
        }
        loadCell(c, radius, g);
        const bool K = cellInK(g);
        const std::uint32_t old = __atomic_load_n(&c->info(), __ATOMIC_RELAXED);
        bool hullFacet[4];
        for (int l = 0; l < 4; ++l) hullFacet[l] = (old >> (cgal::hullShift + l)) & 1u;
        if (Contacts)
        {
            std::uint32_t info = (old & cgal::hullMask) | (parity << cgal::parityShift) | (K ? 1u : 0u);
            for (int l = 0; l < 4; ++l)
                if (facetCandidate(g, l)) info |= 2u << l;
            __atomic_store_n(&c->info(), info, __ATOMIC_RELAXED);
            for (int e = 0; e < 6; ++e)
            {
                std::uint8_t fl = K ? EdgeTable::inCell : 0;
                if (g.b[e][0] < 0.0 || g.b[e][1] < 0.0) fl |= EdgeTable::attached;
                out.edges->flags(out.edges->slot(g.seq[kEdge[e][0]], g.seq[kEdge[e][1]])) |= fl;
            }
            // Triangles of the complex that are no face of a cell of the
            // complex: unattached from both sides, orthocentre inside the
            // balls.  Decided by whichever of the two cells comes second.
            if (!K)
                for (int l = 0; l < 4; ++l)
                {
                    if (!(info & (2u << l))) continue;
                    if (!hullFacet[l])
                    {
                        const Cell_handle nb = c->neighbor(l);
                        const std::uint32_t ninfo = __atomic_load_n(&nb->info(), __ATOMIC_RELAXED);
                        if (((ninfo >> cgal::parityShift) & 1u) != parity)
                        {
                            // Not seen yet: it decides, unless another thread
                            // is at it right now; settled after the sweep.
                            if (threaded) out.pending.emplace_back(c, l);
                            continue;
                        }
                        if (ninfo & 1u) continue; // its edges are marked already
                        if (!(ninfo & (2u << nb->index(c)))) continue;
                    }
                    const std::int32_t s0 = g.seq[(l + 1) & 3], s1 = g.seq[(l + 2) & 3], s2 = g.seq[(l + 3) & 3];
                    out.edges->flags(out.edges->slot(s0, s1)) |= EdgeTable::inTriangle;
                    out.edges->flags(out.edges->slot(s1, s2)) |= EdgeTable::inTriangle;
                    out.edges->flags(out.edges->slot(s0, s2)) |= EdgeTable::inTriangle;
                }
        }

        if (Volumes)
        {
            for (int e = 0; e < 6; ++e)
            {
                if (g.a[e][0] <= 0.0) ++out.negA[g.seq[kEdge[e][0]]];
                if (g.a[e][1] <= 0.0) ++out.negA[g.seq[kEdge[e][1]]];
            }
            const bool slow = hullFacet[0] || hullFacet[1] || hullFacet[2] || hullFacet[3] || farLegs(g);
            if (!slow)
                cellVolumesFast(g, K, out.acc, out.halfOmega);
            else
                for (int e = 0; e < 6; ++e)
                {
                    const int vi[2] = {kEdge[e][0], kEdge[e][1]};
                    const double hh[2] = {g.h[kEdge[e][3]], g.h[kEdge[e][2]]};
                    for (int side = 0; side < 2; ++side)
                    {
                        const int v = vi[side];
                        const double a = g.a[e][side];
                        const double r = g.r[v];
                        double sum = 0.0;
                        for (int f = 0; f < 2; ++f)
                        {
                            sum += sgn(a) * sgn(g.b[e][f]) * sgn(hh[f]) *
                                   orthoscheme<Part::Plane>(std::abs(a), legOrInf(g.b[e][f], r),
                                                            legOrInf(hh[f], r), r);
                            // The ray of a hull facet: the piece out to infinity.
                            const int facet = kEdge[e][f == 0 ? 3 : 2];
                            if (hullFacet[facet])
                                sum += sgn(a) * sgn(g.b[e][f]) *
                                       orthoscheme<Part::Plane>(std::abs(a), legOrInf(g.b[e][f], r), inf, r);
                        }
                        out.acc[g.seq[v]] += sum;
                    }
                }
        }
        if (Films)
        {
            for (int e = 0; e < 6; ++e)
            {
                const std::int32_t si = g.seq[kEdge[e][0]], sj = g.seq[kEdge[e][1]];
                const std::int64_t slot = out.edges->slot(si, sj);
                const std::int32_t ci = slotContact[slot];
                if (ci < 0) continue;
                const double a = std::abs(g.a[e][0]);
                const double r = g.r[kEdge[e][0]];
                const double hh[2] = {g.h[kEdge[e][3]], g.h[kEdge[e][2]]};
                double sum = 0.0;
                for (int f = 0; f < 2; ++f)
                {
                    sum += sgn(g.b[e][f]) * sgn(hh[f]) *
                           orthoscheme<Part::Film>(a, std::abs(g.b[e][f]), legOrInf(hh[f], r), r);
                    const int facet = kEdge[e][f == 0 ? 3 : 2];
                    if (hullFacet[facet])
                        sum += sgn(g.b[e][f]) * orthoscheme<Part::Film>(a, std::abs(g.b[e][f]), inf, r);
                }
                films[ci] += sum;
            }
        }
    }
}

// One pass over the finite cells (dimension 3), split over `threads` threads
// that each keep their own edge table and volume sums.
template <bool Contacts, bool Volumes, bool Films>
void PowerDiagram::Impl::sweep3()
{
    const std::size_t nv = vertexOfSeq.size();
    if (Films) films.assign(contacts.size(), 0.0);
    // Cells seen in this sweep carry its parity (see CellInfo).
    if (Contacts) ++sweeps;
    const std::uint32_t parity = sweeps & 1u;
    // Films read the finished tables; they are not on the solver's path.
    const int nt = Films ? 1 : std::max(1, std::min(threads, 2));

    std::vector<SweepOut> out(nt);
    std::vector<EdgeTable> extraTables(Contacts ? nt - 1 : 0);
    for (int t = 0; t < nt; ++t)
    {
        out[t].edges = (t == 0 || !Contacts) ? &edges : &extraTables[t - 1];
        if (Contacts && t > 0) out[t].edges->reset(nv);
        if (Volumes)
        {
            out[t].acc.assign(nv, 0.0);
            out[t].halfOmega.assign(nv, AngleProduct());
            out[t].negA.assign(nv, 0);
        }
    }
    const Cell_handle* first = cells.data();
    const Cell_handle* last = first + cells.size();
    const Cell_handle* middle = first + cells.size() / 2;
    if (nt == 1)
        sweepRange<Contacts, Volumes, Films>(first, last, parity, false, out[0]);
    else
    {
        std::thread worker([&] { sweepRange<Contacts, Volumes, Films>(middle, last, parity, true, out[1]); });
        sweepRange<Contacts, Volumes, Films>(first, middle, parity, true, out[0]);
        worker.join();
        if (Contacts)
        {
            edges.mergeFrom(extraTables[0]);
            // Facets whose two cells were processed concurrently.
            for (int t = 0; t < nt; ++t)
                for (const auto& cl : out[t].pending)
                {
                    const Cell_handle c = cl.first, nb = c->neighbor(cl.second);
                    if ((nb->info() & 1u) || !(nb->info() & (2u << nb->index(c)))) continue;
                    const int l = cl.second;
                    const std::int32_t s0 = c->vertex((l + 1) & 3)->info().seq, s1 = c->vertex((l + 2) & 3)->info().seq,
                                       s2 = c->vertex((l + 3) & 3)->info().seq;
                    edges.flags(edges.slot(s0, s1)) |= EdgeTable::inTriangle;
                    edges.flags(edges.slot(s1, s2)) |= EdgeTable::inTriangle;
                    edges.flags(edges.slot(s0, s2)) |= EdgeTable::inTriangle;
                }
        }
        if (Volumes)
            for (std::size_t k = 0; k < nv; ++k)
            {
                out[0].acc[k] += out[1].acc[k];
                out[0].negA[k] += out[1].negA[k];
            }
    }
    if (Contacts) emitContacts();
    if (Volumes)
        for (int t = 0; t < nt; ++t)
            for (std::size_t k = 0; k < nv; ++k)
            {
                const double r = radius[k];
                out[0].acc[k] -= 2.0 / 3.0 * r * r * r * out[t].halfOmega[k].angle();
            }
    if (Volumes || Films) hullWedges(Volumes ? &out[0].acc : nullptr, Films);
    if (Volumes) finishVolumes(out[0].acc, out[0].negA);
}

// An unbounded power face (dual of a hull edge e) is not covered by the
// pieces over its edges: from c_e, its recession wedge between the two rays
// (outward normals of the two hull facets at e) is left.  Its cone meets the
// ball in a sector-shaped piece of angle psi = exterior dihedral angle.
void PowerDiagram::Impl::hullWedges(std::vector<double>* acc, bool withFilms)
{
    std::vector<Cell_handle> outside;
    rt.incident_cells(rt.infinite_vertex(), std::back_inserter(outside));
    auto outwardNormal = [&](Cell_handle ci, double* n) {
        const int li = ci->index(rt.infinite_vertex());
        const Cell_handle fc = ci->neighbor(li);
        const Weighted_point& p4 = fc->vertex(fc->index(ci))->point();
        const Weighted_point& p0 = ci->vertex((li + 1) & 3)->point();
        const Weighted_point& p1 = ci->vertex((li + 2) & 3)->point();
        const Weighted_point& p2 = ci->vertex((li + 3) & 3)->point();
        const double e1[3] = {p1.x() - p0.x(), p1.y() - p0.y(), p1.z() - p0.z()};
        const double e2[3] = {p2.x() - p0.x(), p2.y() - p0.y(), p2.z() - p0.z()};
        cross(e1, e2, n);
        double len = std::sqrt(dot(n, n));
        if (!(len > 1e-8 * std::sqrt(dot(e1, e1) * dot(e2, e2))))
        {
            // A facet that round-off makes (nearly) collinear, on the flat hull
            // of a nearly collinear set: the normal from the exact cross product.
            const Exact::Vector_3 E = CGAL::cross_product(
                Exact::Point_3(p1.x(), p1.y(), p1.z()) - Exact::Point_3(p0.x(), p0.y(), p0.z()),
                Exact::Point_3(p2.x(), p2.y(), p2.z()) - Exact::Point_3(p0.x(), p0.y(), p0.z()));
            for (int k = 0; k < 3; ++k) n[k] = CGAL::to_double(E[k]);
            len = std::sqrt(dot(n, n));
        }
        // Exact side test: in a flat hull the fourth vertex is nearly in the
        // facet plane and a dot product would be noise.
        if (CGAL::orientation(p0.point(), p1.point(), p2.point(), p4.point()) == CGAL::POSITIVE) len = -len;
        for (int k = 0; k < 3; ++k) n[k] /= len;
    };
    for (Cell_handle ci : outside)
    {
        const int li = ci->index(rt.infinite_vertex());
        double n1[3];
        outwardNormal(ci, n1);
        for (int o = 0; o < 4; ++o)
        {
            if (o == li) continue;
            const Cell_handle nb = ci->neighbor(o); // shares the hull edge opposite o
            // Each hull edge once, from the side whose far vertex has the
            // smaller bubble index (not by address: the sums must come out
            // the same, bit for bit, in every replica of the foam).
            if (nb->vertex(nb->index(ci))->info().id < ci->vertex(o)->info().id) continue;
            double n2[3], c12[3];
            outwardNormal(nb, n2);
            cross(n1, n2, c12);
            const double psi = std::atan2(std::sqrt(dot(c12, c12)), dot(n1, n2));
            int v[2], k = 0;
            for (int q = 0; q < 4; ++q)
                if (q != li && q != o) v[k++] = q;
            const Vertex_handle vi = ci->vertex(v[0]), vj = ci->vertex(v[1]);
            const Weighted_point &pi_ = vi->point(), &pj = vj->point();
            const double d[3] = {pj.x() - pi_.x(), pj.y() - pi_.y(), pj.z() - pi_.z()};
            const double L2 = dot(d, d), L = std::sqrt(L2);
            const double ai = (L2 + pi_.weight() - pj.weight()) / (2.0 * L);
            const double rho2 = pi_.weight() - ai * ai;
            if (rho2 <= 0.0) continue; // the ball does not reach the face plane
            if (acc)
            {
                const Vertex_handle vv[2] = {vi, vj};
                const double a[2] = {ai, L - ai};
                for (int side = 0; side < 2; ++side)
                {
                    const double r = radius[vv[side]->info().seq];
                    const double aa = std::abs(a[side]);
                    (*acc)[vv[side]->info().seq] += sgn(a[side]) * psi / 3.0 * (aa * rho2 / 2.0 - r * r * (r - aa));
                }
            }
            if (withFilms)
            {
                const std::int32_t c = slotContact[edges.slot(vi->info().seq, vj->info().seq)];
                if (c >= 0) films[c] += 0.5 * rho2 * psi;
            }
        }
    }
}

// The finite cells as an array, so that a sweep can be split between
// threads.  (Sorting them by vertex address for locality was tried: no gain,
// CGAL's containers are coherent enough.)  Their flags are cleared here when
// asked: a fresh build's cells are constructed with none, and not writing
// them spares a pass over the cells' memory (about 80 bytes each).
void PowerDiagram::Impl::collectCells(bool clearFlags)
{
    cells.clear();
    if (rt.dimension() != 3) return;
    cells.reserve(rt.number_of_cells()); // O(1); number_of_finite_cells() walks all cells
    for (auto c = rt.finite_cells_begin(); c != rt.finite_cells_end(); ++c)
    {
        if (clearFlags) c->info() = 0;
        cells.push_back(c);
    }
}

void PowerDiagram::Impl::emitContacts()
{
    contacts.clear();
    weak.clear();
    films.clear(); // they were parallel to the old contacts
    haveFilms = false;
    slotContact.assign(edges.numSlots(), -1);
    edges.forEach([&](std::int32_t s, std::int32_t t, std::int64_t slot) {
        const std::uint8_t fl = edges.flags(slot);
        bool inK = (fl & (EdgeTable::inCell | EdgeTable::inTriangle)) != 0;
        if (!inK && !(fl & EdgeTable::attached))
        {
            // Unattached edge: in the complex iff the lens is not empty.
            const Weighted_point& p = vertexOfSeq[s]->point();
            const Weighted_point& q = vertexOfSeq[t]->point();
            const double dx = q.x() - p.x(), dy = q.y() - p.y(), dz = q.z() - p.z();
            const double L2 = dx * dx + dy * dy + dz * dz;
            const double a = (L2 + p.weight() - q.weight()) / (2.0 * std::sqrt(L2));
            inK = a * a < p.weight();
        }
        const std::int32_t i = idOfSeq[s], j = idOfSeq[t];
        const BubblePair pr{std::min(i, j), std::max(i, j)};
        if (inK)
        {
            slotContact[slot] = std::int32_t(contacts.size());
            contacts.push_back(pr);
        }
        else
            weak.push_back(pr);
    });
    haveContacts = true;
}

void PowerDiagram::Impl::finishVolumes(const std::vector<double>& acc, const std::vector<std::int32_t>& negA)
{
    volumes.assign(n, 0.0);
    for (std::size_t s = 0; s < vertexOfSeq.size(); ++s)
    {
        const double r = radius[s];
        double v = acc[s];
        // The plane parts leave out r^3 Ω/3 for every piece; over a vertex
        // those solid angles add up to the whole sphere if x_i lies in its
        // own power cell (all planes on the far side), else to nothing --
        // bounded cell or not (the recession cone of an unbounded cell is
        // covered by the pieces out to infinity and the hull wedges).
        if (negA[s] == 0) v += 4.0 / 3.0 * pi * r * r * r;
        volumes[idOfSeq[s]] = std::max(v, 0.0);
    }
    haveVolumes = true;
}

// Dimensions 0, 1 and 2: every power cell is unbounded (a prism over the 2D
// diagram, or a slab), so every vertex sums plane parts; pieces are extruded
// to +-infinity (factor 2 in dimension 2, 4 in dimension 1).
template <bool Contacts, bool Volumes, bool Films>
void PowerDiagram::Impl::sweepLow()
{
    const std::size_t nv = vertexOfSeq.size();
    std::vector<double> acc(nv, 0.0);
    std::vector<std::int32_t> negA(nv, 0);
    if (Films) films.assign(contacts.size(), 0.0);
    const int dim = rt.dimension();

    auto pointOf = [&](Vertex_handle v, double* P) {
        P[0] = v->point().x();
        P[1] = v->point().y();
        P[2] = v->point().z();
    };
    auto planePos = [&](const double* Pi, double wi, const double* Pj, double wj, double& L) {
        double d[3] = {Pj[0] - Pi[0], Pj[1] - Pi[1], Pj[2] - Pi[2]};
        const double L2 = dot(d, d);
        L = std::sqrt(L2);
        return (L2 + wi - wj) / (2.0 * L);
    };

    if (dim == 1)
    {
        for (auto e = rt.finite_edges_begin(); e != rt.finite_edges_end(); ++e)
        {
            const Vertex_handle vi = e->first->vertex(e->second), vj = e->first->vertex(e->third);
            double Pi[3], Pj[3], L;
            pointOf(vi, Pi);
            pointOf(vj, Pj);
            const std::int32_t si = vi->info().seq, sj = vj->info().seq;
            const double ai = planePos(Pi, vi->point().weight(), Pj, vj->point().weight(), L);
            const double a[2] = {ai, L - ai};
            const std::int32_t s[2] = {si, sj};
            if (Contacts)
            {
                const std::int64_t slot = edges.slot(si, sj);
                if (ai * ai < radius[si] * radius[si]) edges.flags(slot) |= EdgeTable::inCell;
                else edges.flags(slot) |= EdgeTable::attached;
            }
            if (Volumes)
                for (int k = 0; k < 2; ++k)
                {
                    if (a[k] <= 0.0) ++negA[s[k]];
                    acc[s[k]] += 4.0 * sgn(a[k]) * orthoscheme<Part::Plane>(std::abs(a[k]), inf, inf, radius[s[k]]);
                }
            if (Films)
            {
                const std::int32_t ci = slotContact[edges.slot(si, sj)];
                if (ci >= 0) films[ci] += 4.0 * orthoscheme<Part::Film>(std::abs(ai), inf, inf, radius[si]);
            }
        }
    }
    else if (dim == 2)
    {
        for (auto f = rt.finite_facets_begin(); f != rt.finite_facets_end(); ++f)
        {
            const Cell_handle c = f->first;
            double P[3][3], w[3];
            std::int32_t s[3];
            for (int k = 0; k < 3; ++k)
            {
                pointOf(c->vertex(k), P[k]);
                w[k] = c->vertex(k)->point().weight();
                s[k] = c->vertex(k)->info().seq;
            }
            // Orthocentre in the plane, relative to vertex 0.
            double d1[3], d2[3];
            for (int k = 0; k < 3; ++k)
            {
                d1[k] = P[1][k] - P[0][k];
                d2[k] = P[2][k] - P[0][k];
            }
            const double g11 = dot(d1, d1), g12 = dot(d1, d2), g22 = dot(d2, d2);
            const double q1 = 0.5 * (g11 - w[1] + w[0]), q2 = 0.5 * (g22 - w[2] + w[0]);
            const double G = g11 * g22 - g12 * g12;
            double y[3];
            // A nearly collinear face (rounding makes "collinear" input
            // two-dimensional): orthocentre and frame signs exactly.
            const bool flat = !(G > 1e-10 * g11 * g22); // G / (g11 g22) = sin^2 of the angle at vertex 0
            Exact::Point_3 EP[3];
            Exact::Point_3 EC;
            if (!flat)
            {
                const double al = (q1 * g22 - q2 * g12) / G, be = (q2 * g11 - q1 * g12) / G;
                for (int k = 0; k < 3; ++k) y[k] = al * d1[k] + be * d2[k];
            }
            else
            {
                Exact::Weighted_point_3 EW[3];
                for (int k = 0; k < 3; ++k)
                {
                    EP[k] = Exact::Point_3(P[k][0], P[k][1], P[k][2]);
                    EW[k] = Exact::Weighted_point_3(EP[k], w[k]);
                }
                EC = Exact().construct_weighted_circumcenter_3_object()(EW[0], EW[1], EW[2]);
                const Exact::Vector_3 Y = EC - EP[0];
                for (int k = 0; k < 3; ++k) y[k] = CGAL::to_double(Y[k]);
            }
            const bool K = dot(y, y) - w[0] <= 0.0;

            for (int k = 0; k < 3; ++k) // edge opposite k
            {
                const int i = (k + 1) % 3, j = (k + 2) % 3;
                double L;
                const double ai = planePos(P[i], w[i], P[j], w[j], L);
                double u[3], dk[3], yi[3];
                for (int c3 = 0; c3 < 3; ++c3)
                {
                    u[c3] = (P[j][c3] - P[i][c3]) / L;
                    dk[c3] = P[k][c3] - P[i][c3];
                    yi[c3] = y[c3] - (P[i][c3] - P[0][c3]);
                }
                const double t = dot(dk, u);
                double m[3];
                for (int c3 = 0; c3 < 3; ++c3) m[c3] = dk[c3] - t * u[c3];
                const double mlen = std::sqrt(dot(m, m));
                double b = dot(yi, m) / mlen;
                if (flat)
                {
                    const Exact::Vector_3 EU = EP[j] - EP[i], EK = EP[k] - EP[i];
                    const Exact::Vector_3 EM = EK * (EU * EU) - EU * (EK * EU); // in the plane, towards k
                    b = exactSignedDistance(EC - EP[i], EM, Exact::FT(1));
                }
                // In 2D a face is the facet (cell, 3) of its cell.
                const bool hullEdge = rt.is_infinite(c->neighbor(k), 3);
                if (Contacts)
                {
                    std::uint8_t fl = K ? EdgeTable::inCell : 0;
                    if (b < 0.0) fl |= EdgeTable::attached;
                    edges.flags(edges.slot(s[i], s[j])) |= fl;
                }
                const double a[2] = {ai, L - ai};
                const int vv[2] = {i, j};
                if (Volumes)
                    for (int side = 0; side < 2; ++side)
                    {
                        const std::int32_t sv = s[vv[side]];
                        const double r = radius[sv];
                        double sum = 2.0 * sgn(a[side]) * sgn(b) *
                                     orthoscheme<Part::Plane>(std::abs(a[side]), legOrInf(b, r), inf, r);
                        if (hullEdge)
                            sum += 2.0 * sgn(a[side]) * orthoscheme<Part::Plane>(std::abs(a[side]), inf, inf, r);
                        acc[sv] += sum;
                    }
                if (Films)
                {
                    const std::int32_t ci = slotContact[edges.slot(s[i], s[j])];
                    if (ci >= 0)
                    {
                        const double r = radius[s[i]];
                        films[ci] += 2.0 * sgn(b) * orthoscheme<Part::Film>(std::abs(ai), legOrInf(b, r), inf, r);
                        if (hullEdge) films[ci] += 2.0 * orthoscheme<Part::Film>(std::abs(ai), inf, inf, r);
                    }
                }
            }
        }
        if (Volumes)
        {
            // x_i in its own cell: count each edge once, through the finite edges.
            for (auto e = rt.finite_edges_begin(); e != rt.finite_edges_end(); ++e)
            {
                const Vertex_handle vi = e->first->vertex(e->second), vj = e->first->vertex(e->third);
                double Pi[3], Pj[3], L;
                pointOf(vi, Pi);
                pointOf(vj, Pj);
                const double ai = planePos(Pi, vi->point().weight(), Pj, vj->point().weight(), L);
                if (ai <= 0.0) ++negA[vi->info().seq];
                if (L - ai <= 0.0) ++negA[vj->info().seq];
            }
        }
    }
    if (Contacts) emitContacts();
    if (Volumes)
    {
        // Dimension 0 (a single vertex): no pieces, the whole ball.
        finishVolumes(acc, negA);
    }
}

PowerDiagram::PowerDiagram() : impl_(new Impl) {}
PowerDiagram::~PowerDiagram() = default;
PowerDiagram::PowerDiagram(PowerDiagram&&) noexcept = default;
PowerDiagram& PowerDiagram::operator=(PowerDiagram&&) noexcept = default;

namespace {

// The sweep multiplies up to six lengths in plain doubles (the orthocentre's
// flatness test: three squared edge lengths): lengths up to 1e50 stay
// finite, and a set that spans at least 1e-35 keeps the sixth powers of its
// (round-off limited) differences normal.
constexpr double kMaxLength = 1e50, kMinSpan = 1e-35;

void checkBubbles(std::size_t n, const double* x, const double* y, const double* z, const double* r)
{
    if (n > std::size_t(INT32_MAX)) throw std::invalid_argument("froth::PowerDiagram: too many bubbles");
    double span = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(z[i]) || !std::isfinite(r[i]) ||
            r[i] < 0.0)
            throw std::invalid_argument("froth::PowerDiagram: bubble " + std::to_string(i) +
                                        " has a non-finite centre or an invalid radius");
        const double m = std::max(std::max(std::abs(x[i]), std::abs(y[i])), std::max(std::abs(z[i]), r[i]));
        if (m > kMaxLength)
            throw std::invalid_argument("froth::PowerDiagram: bubble " + std::to_string(i) +
                                        " has a coordinate or radius beyond 1e50 (products of lengths would overflow)");
        span = std::max(span, m);
    }
    if (span > 0.0 && span < kMinSpan)
        throw std::invalid_argument("froth::PowerDiagram: every coordinate and radius is below 1e-35 in magnitude "
                                    "(products of lengths would underflow): scale the set");
}

} // namespace

void PowerDiagram::build(std::size_t n, const double* x, const double* y, const double* z, const double* r)
{
    rebuild(n, x, y, z, r, false);
}

void PowerDiagram::rebuild(std::size_t n, const double* x, const double* y, const double* z, const double* r,
                           bool lastOrder)
{
    checkBubbles(n, x, y, z, r);
    // CGAL's range insert with info sorts indices and then reads the points
    // through them, at random (a cache miss per point at 1M); sorting the
    // points with their info and inserting them in that order reads memory
    // in sequence.  Same spatial sort, same insertion, same triangulation.
    struct Item
    {
        cgal::Point p;
        double w;
        cgal::VertexInfo info;
    };
    //
    // The same bubbles a step later (lastOrder) are inserted in the order of
    // the last build: they moved by less than a radius, so that order is
    // still spatially coherent (CGAL's spatial_sort, a biased randomised
    // order along Hilbert curves), and the sort is not paid again.
    Impl& m = *impl_;
    std::vector<Item> items;
    items.reserve(n);
    // Sorted again every 32 builds all the same: over many steps a rising
    // foam moves far.
    const bool reuse = lastOrder && m.insertion.size() == n && m.reuses < 32;
    m.reuses = reuse ? m.reuses + 1 : 0;
    for (std::size_t k = 0; k < n; ++k)
    {
        const std::size_t i = reuse ? std::size_t(m.insertion[k]) : k;
        items.push_back({cgal::Point(x[i], y[i], z[i]), r[i] * r[i], cgal::VertexInfo{std::int32_t(i), -1}});
    }
    m.clearResults();
    m.rt.clear();
    m.n = n;
    if (!reuse)
    {
        auto point = [](const Item& it) -> const cgal::Point& { return it.p; };
        typedef boost::function_property_map<decltype(point), Item, const cgal::Point&> PointMap;
        CGAL::spatial_sort(items.begin(), items.end(),
                           CGAL::Spatial_sort_traits_adapter_3<cgal::K, PointMap>(PointMap(point)));
        m.insertion.resize(n);
        for (std::size_t k = 0; k < n; ++k) m.insertion[k] = items[k].info.id;
    }
    Cell_handle hint;
    for (const Item& it : items)
    {
        const Weighted_point p(it.p, it.w);
        Rt::Locate_type lt;
        int li, lj;
        const Cell_handle c = m.rt.locate(p, lt, li, lj, hint);
        const Vertex_handle v = m.rt.insert(p, lt, c, li, lj);
        if (v != Vertex_handle())
        {
            v->info() = it.info;
            hint = v->cell();
        }
        else
            hint = c;
    }
    std::vector<Item>().swap(items);

    m.remap(n, true);
    m.findDuplicates(x, y, z, r);
    m.built = true;
}

// Which hidden bubbles are exact duplicates of a kept one.
void PowerDiagram::Impl::findDuplicates(const double* x, const double* y, const double* z, const double* r)
{
    duplicates.clear();
    if (hidden.empty()) return;
    auto key = [](double a, double b, double c, double d) {
        std::uint64_t h = 1469598103934665603ull;
        for (double v : {a, b, c, d})
        {
            std::uint64_t bits;
            std::memcpy(&bits, &v, sizeof bits);
            h = (h ^ bits) * 1099511628211ull;
        }
        return h;
    };
    std::unordered_multimap<std::uint64_t, std::int32_t> byKey;
    // A bit per key hash in front of the map: most vertices are no duplicate
    // and are turned away by one bit test.
    std::vector<std::uint64_t> maybe(std::size_t(1) << 14, 0); // 2^20 bits
    auto bit = [](std::uint64_t h) { return (h >> 7) & ((std::uint64_t(1) << 20) - 1); };
    for (std::int32_t i : hidden)
    {
        const std::uint64_t h = key(x[i], y[i], z[i], r[i] * r[i]);
        byKey.emplace(h, i);
        maybe[bit(h) >> 6] |= std::uint64_t(1) << (bit(h) & 63);
    }
    for (const Vertex_handle v : vertexOfSeq)
    {
        const Weighted_point& p = v->point();
        const std::uint64_t h = key(p.x(), p.y(), p.z(), p.weight());
        if (!(maybe[bit(h) >> 6] >> (bit(h) & 63) & 1)) continue;
        auto range = byKey.equal_range(h);
        for (auto it = range.first; it != range.second; ++it)
        {
            const std::int32_t i = it->second;
            if (x[i] == p.x() && y[i] == p.y() && z[i] == p.z() && r[i] * r[i] == p.weight())
                duplicates.push_back({i, v->info().id});
        }
    }
    std::sort(duplicates.begin(), duplicates.end(),
              [](const BubblePair& a, const BubblePair& b) { return a.i < b.i; });
}

// Is the triangulation, with its vertices at their current points, still the
// regular triangulation of them?  Positively oriented finite cells, every
// facet locally regular (the mirror vertex outside the cell's power sphere)
// and a locally convex hull certify it: the lifted surface is then locally,
// hence globally, convex, so it is the lower hull of the lifted points and no
// vertex is redundant.  CGAL's own predicates (exact, perturbed as in its
// construction) decide.  `once` skips finite facets seen from the other side.
int PowerDiagram::Impl::failingFacet(Cell_handle c, bool once) const
{
    if (rt.is_infinite(c))
    {
        // The side of its hull facet's plane: the neighbours' apices (the
        // finite cell's, the adjacent hull facets' far vertices) lie inside.
        for (int k = 0; k < 4; ++k)
        {
            const Cell_handle d = c->neighbor(k);
            const Vertex_handle q = d->vertex(d->index(c));
            if (!rt.is_infinite(q) && rt.side_of_power_sphere(c, q->point(), true) == CGAL::ON_BOUNDED_SIDE)
                return k;
        }
        return regular;
    }
    const auto orientation = rt.geom_traits().orientation_3_object();
    if (orientation(c->vertex(0)->point().point(), c->vertex(1)->point().point(), c->vertex(2)->point().point(),
                    c->vertex(3)->point().point()) != CGAL::POSITIVE)
        return inverted;
    for (int k = 0; k < 4; ++k)
    {
        const Cell_handle d = c->neighbor(k);
        if (rt.is_infinite(d))
        {
            if (rt.side_of_power_sphere(d, c->vertex(k)->point(), true) == CGAL::ON_BOUNDED_SIDE) return k;
            continue;
        }
        const Vertex_handle q = d->vertex(d->index(c));
        // Once: from the side whose far vertex has the smaller bubble index.
        // Not by address: replicated foams (one per MPI rank) must take the
        // same decisions in the same order, whatever their heaps look like.
        if (once && q->info().id < c->vertex(k)->info().id) continue;
        if (rt.side_of_power_sphere(c, q->point(), true) == CGAL::ON_BOUNDED_SIDE) return k;
    }
    return regular;
}

void PowerDiagram::Impl::remap(std::size_t nBubbles, bool fresh)
{
    const std::size_t nv = rt.number_of_vertices();
    vertexOfSeq.resize(nv);
    idOfSeq.resize(nv);
    radius.resize(nv);
    seqOfBubble.assign(nBubbles, -1);
    std::int32_t s = 0;
    auto number = [&](Vertex_handle v) {
        v->info().seq = s;
        vertexOfSeq[s] = v;
        idOfSeq[s] = v->info().id;
        radius[s] = std::sqrt(v->point().weight());
        seqOfBubble[v->info().id] = s;
        ++s;
    };
    if (inputOrder)
    {
        // In the caller's order (see setInputOrder).
        std::vector<Vertex_handle> byBubble(nBubbles);
        for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v) byBubble[v->info().id] = v;
        for (const Vertex_handle v : byBubble)
            if (v != Vertex_handle()) number(v);
    }
    else
        for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v) number(v);
    // Hull facets, marked once so that sweeps need not look at neighbours.
    sweeps = 0;
    collectCells(!fresh);
    infiniteCells.clear();
    if (rt.dimension() == 3)
    {
        rt.incident_cells(rt.infinite_vertex(), std::back_inserter(infiniteCells));
        for (Cell_handle ci : infiniteCells)
        {
            const Cell_handle fc = ci->neighbor(ci->index(rt.infinite_vertex()));
            fc->info() |= 1u << (cgal::hullShift + fc->index(ci));
        }
    }
    hidden.clear();
    for (std::size_t i = 0; i < nBubbles; ++i)
        if (seqOfBubble[i] < 0) hidden.push_back(std::int32_t(i));
}

bool PowerDiagram::update(std::size_t n, const double* x, const double* y, const double* z, const double* r)
{
    Impl& m = *impl_;
    m.repairs = 0;
    // After an update that had to rebuild, the next ones rebuild straight
    // away for a while (doubling): a foam in fast motion pays no
    // certificates it will fail.
    if (!m.built || n != m.n || m.rt.dimension() != 3 || m.wait > 0)
    {
        if (m.wait > 0) --m.wait;
        rebuild(n, x, y, z, r, m.built && n == m.n);
        return false;
    }
    checkBubbles(n, x, y, z, r);
    m.clearResults();
    const std::size_t nv = m.vertexOfSeq.size();
    auto target = [&](std::int32_t i) { return Weighted_point(cgal::Point(x[i], y[i], z[i]), r[i] * r[i]); };
    std::vector<Weighted_point>& old = m.oldPoints;
    old.resize(nv);
    for (std::size_t s = 0; s < nv; ++s)
    {
        const Vertex_handle v = m.vertexOfSeq[s];
        old[s] = v->point();
        v->set_point(target(v->info().id));
        m.radius[s] = r[v->info().id];
    }
    // Vertices of the cells that fail go back to where they were; the cells
    // around them are checked again, until no cell fails (at worst every
    // vertex is back: the old, regular triangulation).
    std::vector<std::uint8_t>& back = m.sentBack;
    back.assign(nv, 0);
    std::vector<std::int32_t>& moved = m.moved; // seqs sent back
    moved.clear();
    std::vector<Cell_handle>& work = m.work;
    work.clear();
    auto sendBack = [&](Vertex_handle v) {
        if (m.rt.is_infinite(v)) return;
        const std::int32_t sq = v->info().seq;
        if (back[sq]) return;
        back[sq] = 1;
        v->set_point(old[sq]);
        moved.push_back(sq);
        m.rt.incident_cells(v, std::back_inserter(work));
    };
    // The vertices of a failing test: the cell's, and the mirror vertex of a
    // failing facet.
    auto fail = [&](Cell_handle c, int f) {
        for (int k = 0; k < 4; ++k) sendBack(c->vertex(k));
        if (f >= 0)
        {
            const Cell_handle d = c->neighbor(f);
            sendBack(d->vertex(d->index(c)));
        }
    };
    // A reinsertion (CGAL's remove, then insert) costs about 20 vertices'
    // share of a rebuild (measured: ~0.12 ms against 5.5 us at 100K), so
    // beyond 2.5 % of the vertices a rebuild is cheaper.
    const std::size_t limit = std::max<std::size_t>(nv / 40, 16);
    for (const auto* list : {&m.cells, &m.infiniteCells})
        for (auto c = list->begin(); c != list->end() && moved.size() <= limit; ++c)
        {
            const int f = m.failingFacet(*c, true);
            if (f != Impl::regular) fail(*c, f);
        }
    while (!work.empty() && moved.size() <= limit)
    {
        const Cell_handle c = work.back();
        work.pop_back();
        const int f = m.failingFacet(c, false);
        if (f != Impl::regular) fail(c, f);
    }
    if (moved.size() > limit)
    {
        m.backoff = std::min(std::max(1, 2 * m.backoff), 16);
        m.wait = m.backoff;
        rebuild(n, x, y, z, r, true);
        return false;
    }
    const bool kept = moved.empty();
    if (!kept)
    {
        // The triangulation is regular again; move the vertices sent back by
        // removing them and inserting their new points (CGAL keeps it
        // regular; a point may come out hidden).
        std::vector<std::int32_t> ids(moved.size());
        for (std::size_t k = 0; k < moved.size(); ++k)
        {
            const Vertex_handle v = m.vertexOfSeq[moved[k]];
            ids[k] = v->info().id;
            m.rt.remove(v);
        }
        Cell_handle hint;
        for (const std::int32_t i : ids)
        {
            const Vertex_handle v = m.rt.insert(target(i), hint);
            if (v != Vertex_handle())
            {
                v->info().id = i;
                hint = v->cell();
            }
        }
    }
    // The hidden bubbles must stay hidden: not in conflict with the cell that
    // holds them (a vertex at the same place hides an equal or lighter one).
    // Those that come out are inserted (which can only hide others more).
    Cell_handle hint = m.cells.empty() || !kept ? m.rt.infinite_cell() : m.cells.front();
    bool inserted = false;
    std::size_t unhidden = 0;
    for (const std::int32_t i : m.hidden)
    {
        const Weighted_point p = target(i);
        Rt::Locate_type lt;
        int li, lj;
        const Cell_handle c = m.rt.locate(p, lt, li, lj, hint);
        const bool stays = lt == Rt::VERTEX ? p.weight() <= c->vertex(li)->point().weight()
                                            : m.rt.side_of_power_sphere(c, p, true) != CGAL::ON_BOUNDED_SIDE;
        hint = c;
        if (stays) continue;
        const Vertex_handle v = m.rt.insert(p, c);
        if (v != Vertex_handle())
        {
            v->info().id = i;
            hint = v->cell();
            inserted = true;
            ++unhidden;
        }
    }
    if (!kept || inserted) m.remap(n, false);
    m.findDuplicates(x, y, z, r);
    m.backoff = 0;
    m.repairs = moved.size() + unhidden;
    return true;
}

namespace {

// Centres as a structure of arrays, for the SoA entry points.
struct CentreArrays
{
    std::vector<double> x, y, z;
    CentreArrays(const std::vector<Eigen::Vector3d>& centres, const std::vector<double>& radii)
    {
        if (centres.size() != radii.size())
            throw std::invalid_argument("froth::PowerDiagram: centres and radii differ in size");
        const std::size_t n = centres.size();
        x.resize(n);
        y.resize(n);
        z.resize(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            x[i] = centres[i].x();
            y[i] = centres[i].y();
            z[i] = centres[i].z();
        }
    }
};

} // namespace

void PowerDiagram::build(const std::vector<Eigen::Vector3d>& centres, const std::vector<double>& radii)
{
    const CentreArrays c(centres, radii);
    build(radii.size(), c.x.data(), c.y.data(), c.z.data(), radii.data());
}

bool PowerDiagram::update(const std::vector<Eigen::Vector3d>& centres, const std::vector<double>& radii)
{
    const CentreArrays c(centres, radii);
    return update(radii.size(), c.x.data(), c.y.data(), c.z.data(), radii.data());
}

void PowerDiagram::computeContacts() { impl_->run<true, false, false>(); }
void PowerDiagram::computeVolumes() { impl_->run<false, true, false>(); }
void PowerDiagram::computeContactsAndVolumes() { impl_->run<true, true, false>(); }
void PowerDiagram::computeFilmAreas()
{
    if (!impl_->haveContacts) computeContacts();
    impl_->run<false, false, true>();
    impl_->haveFilms = true;
}

void PowerDiagram::setThreads(int threads) { impl_->threads = std::max(1, std::min(threads, 2)); }
void PowerDiagram::setInputOrder(bool inputOrder) { impl_->inputOrder = inputOrder; }

std::size_t PowerDiagram::lastRepairs() const { return impl_->repairs; }
std::size_t PowerDiagram::numBubbles() const { return impl_->n; }
int PowerDiagram::dimension() const { return impl_->rt.dimension(); }
const std::vector<std::int32_t>& PowerDiagram::hidden() const { return impl_->hidden; }
const std::vector<BubblePair>& PowerDiagram::duplicates() const { return impl_->duplicates; }
const std::vector<BubblePair>& PowerDiagram::contacts() const { return impl_->contacts; }
const std::vector<BubblePair>& PowerDiagram::weakNeighbours() const { return impl_->weak; }
const std::vector<double>& PowerDiagram::volumes() const { return impl_->volumes; }
const std::vector<double>& PowerDiagram::filmAreas() const { return impl_->films; }

// Film polygons: the power face of each contact, built from the orthocentres
// of the cells around its edge (circulator; on request only), clipped by the
// lens disk.  Unbounded faces are closed far outside the disk.
FilmPolygons PowerDiagram::filmPolygons(double chordTolerance) const
{
    const Impl& m = *impl_;
    FilmPolygons out;
    out.offsets.push_back(0);
    std::vector<std::int32_t> seqOfId(m.n, -1);
    for (std::size_t s = 0; s < m.vertexOfSeq.size(); ++s) seqOfId[m.vertexOfSeq[s]->info().id] = std::int32_t(s);
    const int dim = m.rt.dimension();

    for (const BubblePair& c : m.contacts)
    {
        const Vertex_handle vi = m.vertexOfSeq[seqOfId[c.i]], vj = m.vertexOfSeq[seqOfId[c.j]];
        const Weighted_point &pi_ = vi->point(), &pj = vj->point();
        const double P[3] = {pi_.x(), pi_.y(), pi_.z()};
        double u[3] = {pj.x() - P[0], pj.y() - P[1], pj.z() - P[2]};
        const double L2 = dot(u, u), L = std::sqrt(L2);
        for (double& x : u) x /= L;
        const double a = (L2 + pi_.weight() - pj.weight()) / (2.0 * L);
        const double rho = std::sqrt(std::max(pi_.weight() - a * a, 0.0));
        const double ce[3] = {P[0] + a * u[0], P[1] + a * u[1], P[2] + a * u[2]};
        // Plane basis (e1, e2, u) right-handed.
        double e1[3] = {0, 0, 0}, e2[3];
        e1[std::abs(u[0]) < 0.6 ? 0 : (std::abs(u[1]) < 0.6 ? 1 : 2)] = 1.0;
        const double t = dot(e1, u);
        for (int k = 0; k < 3; ++k) e1[k] -= t * u[k];
        const double n1 = std::sqrt(dot(e1, e1));
        for (double& x : e1) x /= n1;
        cross(u, e1, e2);
        auto to2 = [&](const double* X) {
            const double d[3] = {X[0] - ce[0], X[1] - ce[1], X[2] - ce[2]};
            return Point2{dot(d, e1), dot(d, e2)};
        };

        std::vector<Point2> poly;
        if (dim == 3)
        {
            Cell_handle ch;
            int li, lj;
            if (!m.rt.is_edge(vi, vj, ch, li, lj)) continue;
            std::vector<Cell_handle> ring;
            auto circ = m.rt.incident_cells(ch, li, lj), done = circ;
            do
                ring.push_back(circ);
            while (++circ != done);
            auto orthocentre3 = [&](Cell_handle cc, double* X) {
                CellGeometry g;
                for (int v = 0; v < 4; ++v)
                {
                    const Weighted_point& wp = cc->vertex(v)->point();
                    g.P[v][0] = wp.x();
                    g.P[v][1] = wp.y();
                    g.P[v][2] = wp.z();
                    g.w[v] = wp.weight();
                }
                double y[3];
                orthocentre(g, y);
                for (int k = 0; k < 3; ++k) X[k] = g.P[0][k] + y[k];
            };
            // Far enough that the closing edges stay well outside the disk.
            double reach = rho;
            for (Cell_handle cc : ring)
                if (!m.rt.is_infinite(cc))
                {
                    double X[3];
                    orthocentre3(cc, X);
                    const Point2 q = to2(X);
                    reach = std::max(reach, std::hypot(q.x, q.y));
                }
            const double R = 1e3 * reach;
            // Ray direction in the plane: outward normal of the hull facet
            // (i, j, k) shared by a finite and an infinite cell.
            auto rayDir = [&](Cell_handle finite, Cell_handle infinite) {
                const int opp = finite->index(infinite);
                const Weighted_point& q = finite->vertex(opp)->point();
                const Point2 k2 = [&] {
                    for (int v = 0; v < 4; ++v)
                    {
                        const Vertex_handle w = finite->vertex(v);
                        if (v != opp && w != vi && w != vj)
                        {
                            const double X[3] = {w->point().x(), w->point().y(), w->point().z()};
                            return to2(X);
                        }
                    }
                    return Point2{0, 0};
                }();
                const double Q[3] = {q.x(), q.y(), q.z()};
                const Point2 q2 = to2(Q);
                // In the plane the facet is the line through c_e and k (both
                // project there); the ray leaves away from the opposite vertex.
                Point2 d{-k2.y, k2.x};
                if (d.x * q2.x + d.y * q2.y > 0.0) d = {-d.x, -d.y};
                const double len = std::hypot(d.x, d.y);
                return Point2{d.x / len, d.y / len};
            };
            const std::size_t nr = ring.size();
            for (std::size_t k = 0; k < nr; ++k)
            {
                const Cell_handle cur = ring[k], nxt = ring[(k + 1) % nr];
                const bool curInf = m.rt.is_infinite(cur), nxtInf = m.rt.is_infinite(nxt);
                if (!curInf)
                {
                    double X[3];
                    orthocentre3(cur, X);
                    poly.push_back(to2(X));
                    if (nxtInf)
                    {
                        const Point2 d = rayDir(cur, nxt), o = poly.back();
                        poly.push_back({o.x + R * d.x, o.y + R * d.y});
                    }
                }
                else if (nxtInf)
                {
                    // Between the two rays: a far point on their bisector.
                    const Cell_handle before = ring[(k + nr - 1) % nr], after = ring[(k + 2) % nr];
                    const Point2 d1 = rayDir(before, cur), d2 = rayDir(after, nxt);
                    Point2 b{d1.x + d2.x, d1.y + d2.y};
                    const double bl = std::hypot(b.x, b.y);
                    if (bl > 1e-12) poly.push_back({2.0 * R * b.x / bl, 2.0 * R * b.y / bl});
                }
                else
                {
                    double X[3];
                    orthocentre3(nxt, X);
                    const Point2 d = rayDir(nxt, cur), o = to2(X);
                    poly.push_back({o.x + R * d.x, o.y + R * d.y});
                }
            }
        }
        else
        {
            // Dimension 1 or 2: the face is a strip (or the whole plane)
            // across the line or plane of the centres.
            const double R = 1e3 * rho;
            double lo = -R, hi = R;
            Point2 axis{1.0, 0.0}; // in-plane direction of the strip's width
            if (dim == 2)
            {
                Cell_handle ch;
                int li, lj;
                if (m.rt.is_edge(vi, vj, ch, li, lj))
                {
                    const int lk = 3 - li - lj; // faces have vertices 0..2
                    const Cell_handle faces[2] = {ch, ch->neighbor(lk)};
                    // Width direction: in the plane of the centres, normal to u.
                    const Weighted_point& k0 = ch->vertex(lk)->point();
                    const double K0[3] = {k0.x(), k0.y(), k0.z()};
                    const Point2 kk = to2(K0);
                    const double kl = std::hypot(kk.x, kk.y);
                    axis = {kk.x / kl, kk.y / kl};
                    for (const Cell_handle f : faces)
                    {
                        if (m.rt.is_infinite(f)) continue;
                        double Pf[3][3], wf[3];
                        for (int v = 0; v < 3; ++v)
                        {
                            const Weighted_point& wp = f->vertex(v)->point();
                            Pf[v][0] = wp.x();
                            Pf[v][1] = wp.y();
                            Pf[v][2] = wp.z();
                            wf[v] = wp.weight();
                        }
                        double d1[3], d2[3];
                        for (int k = 0; k < 3; ++k)
                        {
                            d1[k] = Pf[1][k] - Pf[0][k];
                            d2[k] = Pf[2][k] - Pf[0][k];
                        }
                        const double g11 = dot(d1, d1), g12 = dot(d1, d2), g22 = dot(d2, d2);
                        const double q1 = 0.5 * (g11 - wf[1] + wf[0]), q2 = 0.5 * (g22 - wf[2] + wf[0]);
                        const double G = g11 * g22 - g12 * g12;
                        const double al = (q1 * g22 - q2 * g12) / G, be = (q2 * g11 - q1 * g12) / G;
                        double X[3];
                        for (int k = 0; k < 3; ++k) X[k] = Pf[0][k] + al * d1[k] + be * d2[k];
                        const Point2 o = to2(X);
                        const double y = o.x * axis.x + o.y * axis.y;
                        if (f == ch) hi = std::min(hi, y); // the side of k
                        else lo = std::max(lo, y);
                    }
                }
            }
            const Point2 w{-axis.y, axis.x};
            auto at = [&](double s, double v) { return Point2{s * axis.x + v * w.x, s * axis.y + v * w.y}; };
            poly = {at(lo, -R), at(hi, -R), at(hi, R), at(lo, R)};
        }

        double area = 0.0;
        const std::vector<Point2> film = clipDisk(poly, rho, chordTolerance, area);
        for (const Point2& q : film)
            for (int k = 0; k < 3; ++k) out.xyz.push_back(ce[k] + q.x * e1[k] + q.y * e2[k]);
        out.offsets.push_back(std::int64_t(out.xyz.size() / 3));
        out.area.push_back(area);
    }
    return out;
}

} // namespace froth
