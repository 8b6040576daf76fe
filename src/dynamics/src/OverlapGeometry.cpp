// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Contacts from overlapping spheres, with no power diagram: the geometry of
// a fast region's own sub-steps (froth/Topology.h, makeOverlapGeometry).
//
// A region takes many short steps over one of the foam's, and its bubbles
// move little in each, but its fast ones far over all of them: the pairs
// within reach are searched once along the paths the bubbles take at their
// velocities over the region's step (the horizon), with a slack of the
// largest radius round each path (a Verlet list of swept capsules: with
// half of that, the fast bubbles' swerves made every other step search
// again),
// and each step keeps those of them that are neighbours now.  The list
// holds while every bubble is within its slack of its path (then no pair
// outside it can have come within reach) and the bubbles are the same,
// with the same radii.
#include "froth/Topology.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "CellLists.h"
#include "Segments.h"

namespace froth {

namespace {

class OverlapGeometry : public Geometry
{
public:
    explicit OverlapGeometry(Scalar horizon) : horizon_(horizon) {}

    void compute(const Bubbles& b, bool, bool, Topology& t) override
    {
        t.clear();
        const std::size_t n = b.size();
        if (n < 2) return;
        if (!listHolds(b)) search(b);
        for (const auto& p : list_)
        {
            const auto i = std::size_t(p.first), j = std::size_t(p.second);
            const Scalar d2 = (b.x[i] - b.x[j]).squaredNorm(), s = b.r[i] + b.r[j];
            if (d2 < s * s) t.contacts.push_back(p);
            else if (d2 < 4 * s * s) t.weakNeighbours.push_back(p);
        }
    }

private:
    bool listHolds(const Bubbles& b) const
    {
        const std::size_t n = b.size();
        if (id_.size() != n || !std::equal(id_.begin(), id_.end(), b.id.begin()) ||
            !std::equal(r_.begin(), r_.end(), b.r.begin()))
            return false;
        const Scalar most = slack_ * slack_;
        for (std::size_t i = 0; i < n; ++i)
            if (!(pointSegmentDistance2(b.x[i], from_[i], to_[i]) <= most)) return false;
        return true;
    }

    // Every pair whose paths come closer than twice the sum of their radii
    // plus twice the slack, in order (i < j, by i then j): the capsules of
    // radius 2 r + slack round the paths that meet.  Each capsule's box of
    // cells goes in a grid of cells about a typical box across; a pair is
    // tested in the one cell where the lower corner of their boxes'
    // intersection lies.  A capsule spanning more than 16^3 cells of the
    // largest box size is tested against every bubble instead.
    void search(const Bubbles& b)
    {
        const std::size_t n = b.size();
        Scalar rmax = 0;
        for (std::size_t i = 0; i < n; ++i) rmax = std::max(rmax, b.r[i]);
        slack_ = rmax;
        from_.assign(b.x.begin(), b.x.end());
        to_.resize(n);
        id_ = b.id;
        r_ = b.r;
        list_.clear();
        std::vector<Scalar> rho(n);
        std::vector<Vec3> lo(n), hi(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            const Vec3 path = horizon_ * b.v[i];
            to_[i] = path.allFinite() ? Vec3(b.x[i] + path) : b.x[i];
            rho[i] = 2 * b.r[i] + slack_;
            lo[i] = from_[i].cwiseMin(to_[i]) - Vec3::Constant(rho[i]);
            hi[i] = from_[i].cwiseMax(to_[i]) + Vec3::Constant(rho[i]);
        }
        if (!(rmax > 0)) return; // no ball reaches another
        // The far capsules first (and any that is not finite): the grid is
        // laid over the others.
        const Scalar coarse = 2 * (2 * rmax + slack_);
        std::vector<std::uint8_t> far(n, 0);
        std::vector<std::int32_t> farList;
        std::vector<Scalar> extent;
        extent.reserve(n);
        Vec3 origin = Vec3::Constant(INFINITY);
        for (std::size_t i = 0; i < n; ++i)
        {
            const Vec3 span = ((hi[i] - lo[i]) / coarse).array().floor() + 2;
            if (!(span.prod() <= 4096)) { far[i] = 1; farList.push_back(std::int32_t(i)); continue; }
            origin = origin.cwiseMin(lo[i]);
            extent.push_back((hi[i] - lo[i]).maxCoeff());
        }
        Scalar cell = coarse;
        if (!extent.empty())
        {
            std::nth_element(extent.begin(), extent.begin() + extent.size() / 2, extent.end());
            cell = extent[extent.size() / 2];
        }
        auto idx = [&](Scalar c, Scalar o) { return long(std::floor((c - o) / cell)); };
        std::vector<std::array<long, 6>> box(n);
        std::size_t entries = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            if (far[i]) continue;
            box[i] = {idx(lo[i].x(), origin.x()), idx(hi[i].x(), origin.x()), idx(lo[i].y(), origin.y()),
                      idx(hi[i].y(), origin.y()), idx(lo[i].z(), origin.z()), idx(hi[i].z(), origin.z())};
            entries += std::size_t((box[i][1] - box[i][0] + 1) * (box[i][3] - box[i][2] + 1) * (box[i][5] - box[i][4] + 1));
        }
        auto test = [&](std::size_t i, std::size_t j) {
            const Scalar reach = rho[i] + rho[j];
            if (segmentDistance2(from_[i], to_[i], from_[j], to_[j]) < reach * reach)
                list_.push_back({std::int32_t(std::min(i, j)), std::int32_t(std::max(i, j))});
        };
        CellLists grid(entries);
        for (std::size_t i = 0; i < n; ++i)
            if (!far[i])
                for (long x = box[i][0]; x <= box[i][1]; ++x)
                    for (long y = box[i][2]; y <= box[i][3]; ++y)
                        for (long z = box[i][4]; z <= box[i][5]; ++z) grid.add(key(x, y, z), std::int32_t(i));
        grid.finish();
        grid.forEachPairInCell([&](std::uint64_t k, std::int32_t i, std::int32_t j) {
            const auto& p = box[std::size_t(i)];
            const auto& q = box[std::size_t(j)];
            if (k != key(std::max(p[0], q[0]), std::max(p[2], q[2]), std::max(p[4], q[4]))) return;
            test(std::size_t(i), std::size_t(j));
        });
        for (const auto f : farList)
            for (std::size_t j = 0; j < n; ++j)
                if (j != std::size_t(f) && (!far[j] || j > std::size_t(f))) test(std::size_t(f), j);
        std::sort(list_.begin(), list_.end());
        list_.erase(std::unique(list_.begin(), list_.end()), list_.end()); // cell keys that alias
    }

    static std::uint64_t key(long i, long j, long k) { return CellLists::key(i, j, k); }

    Scalar horizon_;
    std::vector<std::pair<std::int32_t, std::int32_t>> list_;
    std::vector<BubbleId> id_;
    std::vector<Scalar> r_;
    std::vector<Vec3> from_, to_; // each bubble's path over the horizon
    Scalar slack_ = 0;
};

} // namespace

std::unique_ptr<Geometry> makeOverlapGeometry(Scalar horizon) { return std::make_unique<OverlapGeometry>(horizon); }

} // namespace froth
