// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth — the sweeps of the power diagram: contacts, exact bubble volumes,
// film areas.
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
#include "PowerDiagramImpl.h"

#include "CellKernels.h"
#include "EdgeTable.h"
#include "Triangulation.h"

#include <froth/BallGeometry.h>
#include <froth/CpuClones.h>

#include <algorithm>
#include <cmath>
#include <thread>
#include <utility>
#include <vector>

namespace froth {

using namespace cell;

// What one thread of a sweep writes.
struct SweepOut
{
    EdgeTable* edges = nullptr;
    std::vector<double> acc;                    // volume sums by seq
    std::vector<AngleProduct> halfOmega;        // Σ sign * Ω/2 of the fast cells, by seq
    std::vector<std::int32_t> negA;             // planes behind x_i, by seq
    std::vector<std::pair<Cell_handle, int>> pending; // facets to settle after a threaded sweep
    std::vector<double> slotFilms;              // film sums by edge slot (films with the contacts)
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
                            double bl = std::abs(g.b[e][f]), hl = std::abs(hh[f]);
                            flagLegs(bl, hl, r);
                            sum += sgn(a) * sgn(g.b[e][f]) * sgn(hh[f]) *
                                   orthoscheme<Part::Plane>(std::abs(a), bl, hl, r);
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
                // With the contacts in the same sweep, which edges are
                // contacts is known only after it: every edge whose power
                // plane cuts its ball is summed by slot.
                const std::int32_t ci = Contacts ? 0 : slotContact[slot];
                if (ci < 0) continue;
                const double a = std::abs(g.a[e][0]);
                const double r = g.r[kEdge[e][0]];
                if (Contacts && !(a < r)) continue;
                const double hh[2] = {g.h[kEdge[e][3]], g.h[kEdge[e][2]]};
                double sum = 0.0;
                for (int f = 0; f < 2; ++f)
                {
                    double bl = std::abs(g.b[e][f]), hl = std::abs(hh[f]);
                    flagLegs(bl, hl, r);
                    sum += sgn(g.b[e][f]) * sgn(hh[f]) * orthoscheme<Part::Film>(a, bl, hl, r);
                    const int facet = kEdge[e][f == 0 ? 3 : 2];
                    if (hullFacet[facet])
                        sum += sgn(g.b[e][f]) * orthoscheme<Part::Film>(a, std::abs(g.b[e][f]), inf, r);
                }
                if (Contacts)
                {
                    if (std::size_t(slot) >= out.slotFilms.size()) out.slotFilms.resize(out.edges->numSlots(), 0.0);
                    out.slotFilms[slot] += sum;
                }
                else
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
    if (Films && !Contacts) films.assign(contacts.size(), 0.0);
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
        if (Contacts && Films)
        {
            out[t].slotFilms.swap(slotFilms); // the last sweep's storage, kept
            out[t].slotFilms.assign(out[t].edges->numSlots(), 0.0);
        }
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
    if (Contacts && Films)
    {
        // One slot per contact: the same sums, in the same cell order, as a
        // sweep of the films alone.
        films.assign(contacts.size(), 0.0);
        const std::vector<double>& sf = out[0].slotFilms;
        for (std::size_t slot = 0; slot < slotContact.size() && slot < sf.size(); ++slot)
            if (slotContact[slot] >= 0) films[slotContact[slot]] = sf[slot];
        slotFilms.swap(out[0].slotFilms);
    }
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
            for (int k = 0; k < 3; ++k) n[k] = exactDouble(E[k]);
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
            const double ai = (L2 + (pi_.weight() - pj.weight())) / (2.0 * L);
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
            const double a = (L2 + (p.weight() - q.weight())) / (2.0 * std::sqrt(L2));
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
        return (L2 + (wi - wj)) / (2.0 * L);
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
            const double q1 = 0.5 * (g11 + (w[0] - w[1])), q2 = 0.5 * (g22 + (w[0] - w[2]));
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
                for (int k = 0; k < 3; ++k) y[k] = exactDouble(Y[k]);
            }
            const bool K = dot(y, y) - w[0] <= 0.0;

            for (int k = 0; k < 3; ++k) // edge opposite k
            {
                const int i = (k + 1) % 3, j = (k + 2) % 3;
                double L;
                const double ai = planePos(P[i], w[i], P[j], w[j], L);
                // m: in the plane, normal to u, towards x_k; from the end
                // nearer x_k (from the far end dk - (dk.u) u cancels to
                // noise where x_k is next to the other end).
                double u[3], dk[3], dkj[3], yi[3];
                for (int c3 = 0; c3 < 3; ++c3)
                {
                    u[c3] = (P[j][c3] - P[i][c3]) / L;
                    dk[c3] = P[k][c3] - P[i][c3];
                    dkj[c3] = P[k][c3] - P[j][c3];
                    yi[c3] = y[c3] - (P[i][c3] - P[0][c3]);
                }
                if (dot(dkj, dkj) < dot(dk, dk))
                    for (int c3 = 0; c3 < 3; ++c3) dk[c3] = dkj[c3];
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

void PowerDiagram::computeContacts() { impl_->run<true, false, false>(); }
void PowerDiagram::computeVolumes() { impl_->run<false, true, false>(); }
void PowerDiagram::computeContactsAndVolumes() { impl_->run<true, true, false>(); }
void PowerDiagram::computeContactsVolumesAndFilms()
{
    Impl& m = *impl_;
    // A sweep with films runs on one thread: with two, the contacts and
    // volumes keep theirs.
    if (m.rt.dimension() != 3 || m.threads > 1)
    {
        computeContactsAndVolumes();
        computeFilmAreas();
        return;
    }
    m.edges.reset(m.vertexOfSeq.size());
    m.sweep3<true, true, true>();
    m.haveFilms = true;
}
void PowerDiagram::computeFilmAreas()
{
    if (!impl_->haveContacts) computeContacts();
    impl_->run<false, false, true>();
    impl_->haveFilms = true;
}

} // namespace froth
