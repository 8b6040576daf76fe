// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth — film polygons: the power face of each contact inside its lens.
#include "PowerDiagramImpl.h"

#include "CellKernels.h"
#include "DiskClip.h"
#include "Triangulation.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <vector>

namespace froth {

using namespace cell;

// Film polygons: the power face of each contact inside its lens disk.  The
// face is the plane of (i, j) where i has no more power than any neighbour k
// of i: the disk's square clipped by one half-plane per neighbour, each from
// the input points (not from the cells' orthocentres, which a nearly flat
// cell puts 1e14 radii away: polygons of a quarter or half the film), then
// clipped by the disk.  On request only (rendering, surfaces).
FilmPolygons PowerDiagram::filmPolygons(double chordTolerance) const
{
    const Impl& m = *impl_;
    FilmPolygons out;
    out.offsets.push_back(0);
    std::vector<std::int32_t> seqOfId(m.n, -1);
    for (std::size_t s = 0; s < m.vertexOfSeq.size(); ++s) seqOfId[m.vertexOfSeq[s]->info().id] = std::int32_t(s);
    std::vector<Vertex_handle> around;
    std::vector<Point2> poly, next;

    for (const BubblePair& c : m.contacts)
    {
        const Vertex_handle vi = m.vertexOfSeq[seqOfId[c.i]], vj = m.vertexOfSeq[seqOfId[c.j]];
        const Weighted_point &pi_ = vi->point(), &pj = vj->point();
        const double P[3] = {pi_.x(), pi_.y(), pi_.z()}, Q[3] = {pj.x(), pj.y(), pj.z()};
        double u[3] = {Q[0] - P[0], Q[1] - P[1], Q[2] - P[2]};
        const double L2 = dot(u, u), L = std::sqrt(L2);
        for (double& x : u) x /= L;
        // Weights first (nearly coincident centres), as in the sweeps; a and
        // aj are the plane's distances from x_i and from x_j.
        const double a = (L2 + (pi_.weight() - pj.weight())) / (2.0 * L);
        const double aj = (L2 + (pj.weight() - pi_.weight())) / (2.0 * L);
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

        const double R = 2.0 * rho;
        poly = {{-R, -R}, {R, -R}, {R, R}, {-R, R}};
        around.clear();
        m.rt.finite_adjacent_vertices(vi, std::back_inserter(around));
        for (const Vertex_handle vk : around)
        {
            if (vk == vj || poly.empty()) continue;
            const Weighted_point& pk = vk->point();
            const double K[3] = {pk.x(), pk.y(), pk.z()};
            // pow_i <= pow_k on the face, from the end nearer x_k (on the
            // face pow_i = pow_j): 2 (X - x_o).E <= |E|^2 + w_o - w_k with
            // E = x_k - x_o, X - x_o = ao u + s e1 + t e2.  From the far end
            // the terms would cancel for a k next to the near one.
            double Ei[3], Ej[3];
            for (int k = 0; k < 3; ++k)
            {
                Ei[k] = K[k] - P[k];
                Ej[k] = K[k] - Q[k];
            }
            const bool fromI = dot(Ei, Ei) <= dot(Ej, Ej);
            const double* E = fromI ? Ei : Ej;
            const double ao = fromI ? a : -aj, wo = fromI ? pi_.weight() : pj.weight();
            const double A = 2.0 * dot(e1, E), B = 2.0 * dot(e2, E);
            const double C = dot(E, E) + (wo - pk.weight()) - 2.0 * ao * dot(u, E);
            if (A == 0.0 && B == 0.0)
            {
                if (C < 0.0) poly.clear(); // a parallel plane in front of the face
                continue;
            }
            next.clear();
            for (std::size_t q = 0; q < poly.size(); ++q)
            {
                const Point2 p0 = poly[q], p1 = poly[(q + 1) % poly.size()];
                const double f0 = A * p0.x + B * p0.y - C, f1 = A * p1.x + B * p1.y - C;
                if (f0 <= 0.0) next.push_back(p0);
                if ((f0 < 0.0 && f1 > 0.0) || (f0 > 0.0 && f1 < 0.0))
                {
                    const double w = f0 / (f0 - f1);
                    next.push_back({p0.x + w * (p1.x - p0.x), p0.y + w * (p1.y - p0.y)});
                }
            }
            poly.swap(next);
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
