#include "froth/Topology.h"

#include <algorithm>
#include <numeric>

namespace froth {

void Topology::clear()
{
    contacts.clear();
    weakNeighbours.clear();
    volumes.clear();
    hidden.clear();
    hasVolumes = false;
    keptTriangulation = false;
    repairs = 0;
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
/// ball they overlap by a sweep along x (hidden bubbles are rare).
void addHiddenContacts(const Bubbles& b, Topology& t)
{
    if (t.hidden.empty()) return;
    const std::size_t n = b.size();
    std::vector<std::int32_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int c) { return b.x[a].x() < b.x[c].x(); });
    const Scalar rmax = *std::max_element(b.r.begin(), b.r.end());
    std::vector<std::uint8_t> isHidden(n, 0);
    for (auto h : t.hidden) isHidden[h] = 1;
    for (auto h : t.hidden)
    {
        const Scalar reach = b.r[h] + rmax;
        auto lo = std::lower_bound(order.begin(), order.end(), b.x[h].x() - reach,
                                   [&](int a, Scalar v) { return b.x[a].x() < v; });
        for (auto it = lo; it != order.end() && b.x[*it].x() <= b.x[h].x() + reach; ++it)
        {
            const int j = *it;
            if (j == h || (isHidden[j] && j < h)) continue; // hidden pairs once
            const Scalar rr = b.r[h] + b.r[j];
            if ((b.x[h] - b.x[j]).squaredNorm() < rr * rr)
                t.contacts.emplace_back(std::min<int>(h, j), std::max<int>(h, j));
        }
    }
}

} // namespace froth
