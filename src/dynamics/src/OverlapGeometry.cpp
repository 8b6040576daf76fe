// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Contacts from overlapping spheres, with no power diagram: the geometry of
// a fast region's own sub-steps (froth/Topology.h, makeOverlapGeometry).
#include "froth/Topology.h"

#include <algorithm>
#include <cmath>

#include "CellLists.h"

namespace froth {

namespace {

class OverlapGeometry : public Geometry
{
public:
    void compute(const Bubbles& b, bool, bool, Topology& t) override
    {
        t.clear();
        const std::size_t n = b.size();
        if (n < 2) return;
        Scalar rmax = 0;
        Vec3 lo = Vec3::Constant(INFINITY);
        for (std::size_t i = 0; i < n; ++i)
        {
            rmax = std::max(rmax, b.r[i]);
            lo = lo.cwiseMin(b.x[i]);
        }
        // Pairs closer than the sum of their radii apart (gap < r_i + r_j)
        // are neighbours: within 4 rmax, the cell's size.
        const Scalar cell = std::max<Scalar>(4 * rmax, 1e-30);
        auto coord = [&](Scalar x, Scalar o) { return long(std::floor((x - o) / cell)); };
        keys_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            keys_[i] = {key(coord(b.x[i].x(), lo.x()), coord(b.x[i].y(), lo.y()), coord(b.x[i].z(), lo.z())),
                        std::int32_t(i)};
        std::sort(keys_.begin(), keys_.end());
        for (std::size_t i = 0; i < n; ++i)
        {
            const long cx = coord(b.x[i].x(), lo.x()), cy = coord(b.x[i].y(), lo.y()), cz = coord(b.x[i].z(), lo.z());
            for (long dx = -1; dx <= 1; ++dx)
                for (long dy = -1; dy <= 1; ++dy)
                    for (long dz = -1; dz <= 1; ++dz)
                    {
                        const std::uint64_t k = key(cx + dx, cy + dy, cz + dz);
                        auto it = std::lower_bound(keys_.begin(), keys_.end(), std::make_pair(k, std::int32_t(-1)));
                        for (; it != keys_.end() && it->first == k; ++it)
                        {
                            const auto j = std::size_t(it->second);
                            if (j <= i) continue;
                            const Scalar d = (b.x[i] - b.x[j]).norm(), s = b.r[i] + b.r[j];
                            const std::pair<std::int32_t, std::int32_t> p{std::int32_t(i), std::int32_t(j)};
                            if (d < s) t.contacts.push_back(p);
                            else if (d < 2 * s) t.weakNeighbours.push_back(p);
                        }
                    }
        }
    }

private:
    static std::uint64_t key(long i, long j, long k) { return CellLists::key(i, j, k); }
    std::vector<std::pair<std::uint64_t, std::int32_t>> keys_;
};

} // namespace

std::unique_ptr<Geometry> makeOverlapGeometry() { return std::make_unique<OverlapGeometry>(); }

} // namespace froth
