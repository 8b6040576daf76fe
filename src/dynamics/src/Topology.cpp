// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
#include "froth/Topology.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace froth {

void Topology::clear()
{
    contacts.clear();
    weakNeighbours.clear();
    approaching.clear();
    volumes.clear();
    filmAreas.clear();
    hidden.clear();
    hasVolumes = false;
    hasFilms = false;
    keptTriangulation = false;
    repairs = 0;
}

void Topology::renumber(const std::vector<std::int32_t>& to)
{
    for (auto* pairs : {&contacts, &weakNeighbours, &approaching})
        for (auto& [i, j] : *pairs)
        {
            const std::int32_t a = to[i], b = to[j];
            i = std::min(a, b);
            j = std::max(a, b);
        }
    for (auto& i : hidden) i = to[i];
    std::sort(hidden.begin(), hidden.end());
    if (!volumes.empty())
    {
        std::vector<Scalar> v(volumes.size());
        for (std::size_t i = 0; i < volumes.size(); ++i) v[to[i]] = volumes[i];
        volumes.swap(v);
    }
}

void Adjacency::build(std::size_t n, const Topology& t, bool withWeak)
{
    offset.assign(n + 1, 0);
    auto count = [&](const auto& pairs) {
        for (const auto& [i, j] : pairs) { ++offset[i + 1]; ++offset[j + 1]; }
    };
    count(t.contacts);
    if (withWeak) count(t.weakNeighbours);
    for (std::size_t i = 0; i < n; ++i) offset[i + 1] += offset[i];
    index.resize(offset[n]);
    std::vector<std::int32_t> fill(offset.begin(), offset.end() - 1);
    auto put = [&](const auto& pairs) {
        for (const auto& [i, j] : pairs) { index[fill[i]++] = j; index[fill[j]++] = i; }
    };
    put(t.contacts);
    if (withWeak) put(t.weakNeighbours);
}

/// Contacts of hidden bubbles: they have no Delaunay edge, so find every
/// ball they overlap in a uniform grid of the centres (cells of the largest
/// radius).  A sweep along x did this before; its slab holds a share of the
/// foam that grows with the box, so the search grew as N^(5/3) and took 15 s
/// of a 27 s step at 1M bubbles.
void addHiddenContacts(const Bubbles& b, Topology& t)
{
    if (t.hidden.empty()) return;
    const std::size_t n = b.size();
    Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
    Scalar rmax = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        lo = lo.cwiseMin(b.x[i]);
        hi = hi.cwiseMax(b.x[i]);
        rmax = std::max(rmax, b.r[i]);
    }
    // Cells of rmax, doubled until there are at most 4 n + 64 of them: a
    // bubble far from the rest (of a flat foam too) must not make the grid
    // huge; the search then visits more bubbles per cell.
    const Vec3 ext = hi - lo;
    Scalar c = std::max(rmax, 1e-300);
    std::array<std::int64_t, 3> dim{1, 1, 1};
    // (A centre that is not finite gives one cell: slow, but no hang.)
    while (ext.allFinite() && std::isfinite(c))
    {
        double cells = 1;
        for (int a = 0; a < 3; ++a)
        {
            const double d = std::floor(ext[a] / c) + 1;
            cells *= d;
            dim[a] = d < 1e9 ? std::int64_t(d) : std::int64_t(1e9);
        }
        if (cells <= 4.0 * double(n) + 64) break;
        c *= 2;
    }
    auto cellAxis = [&](Scalar v, int a) -> std::int64_t {
        const Scalar q = std::floor((v - lo[a]) / c);
        if (!(q > 0)) return 0; // NaN too
        return q < Scalar(dim[a] - 1) ? std::int64_t(q) : dim[a] - 1;
    };
    auto cellOf = [&](std::int64_t ix, std::int64_t iy, std::int64_t iz) { return (iz * dim[1] + iy) * dim[0] + ix; };
    const std::size_t cells = std::size_t(dim[0] * dim[1] * dim[2]);
    auto home = [&](std::size_t i) {
        return std::size_t(cellOf(cellAxis(b.x[i].x(), 0), cellAxis(b.x[i].y(), 1), cellAxis(b.x[i].z(), 2)));
    };
    std::vector<std::int32_t> start(cells + 1, 0), items(n);
    for (std::size_t i = 0; i < n; ++i) ++start[home(i) + 1];
    for (std::size_t k = 0; k < cells; ++k) start[k + 1] += start[k];
    {
        std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t i = 0; i < n; ++i) items[std::size_t(fill[home(i)]++)] = std::int32_t(i);
    }
    std::vector<std::uint8_t> isHidden(n, 0);
    for (auto h : t.hidden) isHidden[h] = 1;
    std::vector<std::int32_t> found;
    for (auto h : t.hidden)
    {
        const Vec3& xh = b.x[h];
        const Scalar reach = b.r[h] + rmax;
        std::array<std::int64_t, 3> a0, a1;
        for (int a = 0; a < 3; ++a)
        {
            a0[a] = cellAxis(xh[a] - reach, a);
            a1[a] = cellAxis(xh[a] + reach, a);
        }
        found.clear();
        for (std::int64_t iz = a0[2]; iz <= a1[2]; ++iz)
            for (std::int64_t iy = a0[1]; iy <= a1[1]; ++iy)
            {
                const std::size_t row = std::size_t(cellOf(0, iy, iz));
                for (std::int32_t k = start[row + std::size_t(a0[0])]; k < start[row + std::size_t(a1[0]) + 1]; ++k)
                {
                    const std::int32_t j = items[std::size_t(k)];
                    if (j == h || (isHidden[j] && j < h)) continue; // hidden pairs once
                    const Scalar rr = b.r[h] + b.r[j];
                    if ((xh - b.x[j]).squaredNorm() < rr * rr) found.push_back(j);
                }
            }
        // Ascending partner: the same contact list whatever the grid.
        std::sort(found.begin(), found.end());
        for (const std::int32_t j : found) t.contacts.emplace_back(std::min<int>(h, j), std::max<int>(h, j));
    }
}

} // namespace froth
