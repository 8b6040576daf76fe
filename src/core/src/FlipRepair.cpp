// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
#include "FlipRepair.h"

#include <algorithm>
#include <array>

namespace froth {
namespace cgal {

namespace {

// A cell by its vertices: a flip destroys cells, so the queue names them by
// what they are and finds them again (or not: flipped away).
typedef std::array<Vertex_handle, 4> Tet;

Tet verticesOf(Cell_handle c) { return {c->vertex(0), c->vertex(1), c->vertex(2), c->vertex(3)}; }

bool findCell(const Rt& rt, const Tet& t, Cell_handle& c)
{
    int i, j, k, l;
    return rt.is_cell(t[0], t[1], t[2], t[3], c, i, j, k, l);
}

// The three vertices around the edge (c, i, j) if it has degree 3.
bool ringOfDegree3(const Rt& rt, Cell_handle c, int i, int j, std::array<Vertex_handle, 3>& ring)
{
    const Vertex_handle u = c->vertex(i), v = c->vertex(j);
    int n = 0, cells = 0;
    Rt::Cell_circulator cc = rt.incident_cells(c, i, j), done = cc;
    do
    {
        if (++cells > 3) return false;
        for (int k = 0; k < 4; ++k)
        {
            const Vertex_handle w = cc->vertex(k);
            if (w == u || w == v || std::find(ring.begin(), ring.begin() + n, w) != ring.begin() + n) continue;
            if (n == 3) return false;
            ring[n++] = w;
        }
    } while (++cc != done);
    return cells == 3 && n == 3;
}

} // namespace

FlipReport flipToRegular(Rt& rt, const std::vector<Cell_handle>& suspects, std::size_t maxFlips)
{
    FlipReport rep;
    std::vector<Tet> queue, stuck;
    queue.reserve(4 * suspects.size());
    for (Cell_handle c : suspects)
        if (!rt.is_infinite(c)) queue.push_back(verticesOf(c));
    std::size_t flipsBefore = 0;
    for (;;)
    {
        while (!queue.empty())
        {
            const Tet t = queue.back();
            queue.pop_back();
            Cell_handle c;
            if (!findCell(rt, t, c) || rt.is_infinite(c)) continue;
            bool bad = false, flipped = false;
            for (int k = 0; k < 4 && !flipped; ++k)
            {
                const Cell_handle d = c->neighbor(k);
                if (rt.is_infinite(d))
                {
                    // A hull facet that is not: not for flips to mend.
                    if (rt.side_of_power_sphere(d, c->vertex(k)->point(), true) == CGAL::ON_BOUNDED_SIDE) return rep;
                    continue;
                }
                const Vertex_handle q = d->vertex(d->index(c));
                if (rt.side_of_power_sphere(c, q->point(), true) != CGAL::ON_BOUNDED_SIDE) continue;
                bad = true;
                if (rep.flips >= maxFlips) return rep;
                const Vertex_handle a = c->vertex(k);
                // 2-3: the segment from a to q crosses the facet; the three
                // new cells share the edge a-q.
                if (rt.flip(c, k))
                {
                    ++rep.flips;
                    flipped = true;
                    Cell_handle e;
                    int ia, iq;
                    if (rt.is_edge(a, q, e, ia, iq))
                    {
                        Rt::Cell_circulator cc = rt.incident_cells(e, ia, iq), done = cc;
                        do queue.push_back(verticesOf(cc));
                        while (++cc != done);
                    }
                    break;
                }
                // 3-2: an edge of the facet with three cells around it; the
                // two new cells share the triangle of its ring.
                for (int m = 1; m < 4 && !flipped; ++m)
                {
                    const int i = (k + m) & 3, j = (k + m % 3 + 1) & 3;
                    std::array<Vertex_handle, 3> ring;
                    if (!ringOfDegree3(rt, c, i, j, ring)) continue;
                    const Vertex_handle u = c->vertex(i), v = c->vertex(j);
                    if (!rt.flip(c, i, j)) continue;
                    ++rep.flips;
                    flipped = true;
                    queue.push_back({ring[0], ring[1], ring[2], u});
                    queue.push_back({ring[0], ring[1], ring[2], v});
                }
            }
            if (bad && !flipped) stuck.push_back(t);
        }
        if (stuck.empty())
        {
            rep.regular = true;
            return rep;
        }
        // Flips elsewhere may have made a stuck facet flippable: again while
        // the last round flipped anything.
        if (rep.flips == flipsBefore) return rep;
        flipsBefore = rep.flips;
        queue.swap(stuck);
        stuck.clear();
    }
}

} // namespace cgal
} // namespace froth
