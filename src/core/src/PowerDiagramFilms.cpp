// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth — film polygons: the power face of each contact inside its lens.
#include "PowerDiagramImpl.h"

#include "CellKernels.h"
#include "DiskClip.h"
#include "Triangulation.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace froth {

using namespace cell;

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
