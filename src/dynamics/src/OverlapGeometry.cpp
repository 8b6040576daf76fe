// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Contacts from overlapping spheres, with no power diagram: the geometry of
// a fast region's own sub-steps (froth/Topology.h, makeOverlapGeometry).
//
// A region takes many short steps over one of the foam's, and its bubbles
// move little in each: the pairs within reach are searched once, with a
// margin (a Verlet list), and each step keeps those of them that are
// neighbours now.  The list holds while no bubble has moved more than half
// the margin since it was searched (then no pair outside it can have come
// within reach) and the bubbles are the same, with the same radii.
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
        if (!listHolds(b)) search(b);
        for (const auto& p : list_)
        {
            const auto i = std::size_t(p.first), j = std::size_t(p.second);
            const Scalar d = (b.x[i] - b.x[j]).norm(), s = b.r[i] + b.r[j];
            if (d < s) t.contacts.push_back(p);
            else if (d < 2 * s) t.weakNeighbours.push_back(p);
        }
    }

private:
    static std::uint64_t key(long i, long j, long k) { return CellLists::key(i, j, k); }

    bool listHolds(const Bubbles& b) const
    {
        const std::size_t n = b.size();
        if (id_.size() != n || !std::equal(id_.begin(), id_.end(), b.id.begin()) ||
            !std::equal(r_.begin(), r_.end(), b.r.begin()))
            return false;
        const Scalar most = 0.25 * margin_ * margin_;
        for (std::size_t i = 0; i < n; ++i)
            if (!((b.x[i] - x_[i]).squaredNorm() <= most)) return false;
        return true;
    }

    // Every pair closer than twice the sum of their radii plus the margin
    // (the largest radius), in order (i < j, by i then j).
    void search(const Bubbles& b)
    {
        const std::size_t n = b.size();
        Scalar rmax = 0;
        Vec3 lo = Vec3::Constant(INFINITY);
        for (std::size_t i = 0; i < n; ++i)
        {
            rmax = std::max(rmax, b.r[i]);
            lo = lo.cwiseMin(b.x[i]);
        }
        margin_ = rmax;
        const Scalar cell = std::max<Scalar>(4 * rmax + margin_, 1e-30);
        auto coord = [&](Scalar x, Scalar o) { return long(std::floor((x - o) / cell)); };
        keys_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            keys_[i] = {key(coord(b.x[i].x(), lo.x()), coord(b.x[i].y(), lo.y()), coord(b.x[i].z(), lo.z())),
                        std::int32_t(i)};
        std::sort(keys_.begin(), keys_.end());
        list_.clear();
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
                            const Scalar reach = 2 * (b.r[i] + b.r[j]) + margin_;
                            if ((b.x[i] - b.x[j]).squaredNorm() < reach * reach)
                                list_.push_back({std::int32_t(i), std::int32_t(j)});
                        }
                    }
        }
        std::sort(list_.begin(), list_.end());
        id_ = b.id;
        r_ = b.r;
        x_ = b.x;
    }

    std::vector<std::pair<std::uint64_t, std::int32_t>> keys_;
    std::vector<std::pair<std::int32_t, std::int32_t>> list_;
    std::vector<BubbleId> id_;
    std::vector<Scalar> r_;
    std::vector<Vec3> x_;
    Scalar margin_ = 0;
};

} // namespace

std::unique_ptr<Geometry> makeOverlapGeometry() { return std::make_unique<OverlapGeometry>(); }

} // namespace froth
