// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// The paper's timing scenes (§7), rebuilt from its text: the container, the
// liquid depth, the bubble sizes and counts, and how the bubbles enter.
// BubbleFoam only, in a still liquid with a flat surface (FlatLiquid, a
// BoxContainer open at the top).  Used by `frothBench --scene` and by
// frothVerify's foam-head cases.
#pragma once

#include <cmath>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "froth/AnalyticFields.h"
#include "froth/BubbleFoam.h"

namespace froth {

struct PaperScene
{
    std::string name, preset;
    Vec3 lo, hi;            ///< container [m]
    Scalar level = 0;       ///< liquid surface height [m]
    Scalar rMin = 0, rMax = 0; ///< radii, log-uniform [m]
    std::size_t bubbles = 0;
    Scalar feedRate = 0;    ///< bubbles/s fed in at the floor; 0: all released in the liquid at t = 0
    Scalar entry = 0, rest = 0; ///< seconds of each phase
};

/// soap4k, coke16k or coke100k; an empty name if unknown.
PaperScene paperScene(const std::string& name);

/// What a frame's state shows (doc/speed-vs-error.md, "The paper's scenes").
struct FrameCheck
{
    Scalar speedRatio = 0;         ///< largest |v| / v_t of the bubble's own size
    Scalar speedRatioCluster = 0;  ///< |v| over the largest v_t of the bubble's cluster (contacts)
    /// Largest |v - u| / v_t of the bubble's own size, u the liquid's
    /// velocity at its centre: the flow the others induce (InducedFlow.h).
    Scalar slipRatio = 0;
    Scalar fastestHeight = 0, fastestRadius = 0; ///< of the bubble with the largest speedRatio
    BubbleClass fastestClass = BubbleClass::liquid;
    Scalar restless = 0;           ///< share faster than 1 radius per second
    Scalar volP50 = 0, volP99 = 0, volMax = 0; ///< |V - V0| / V0 of a fresh exact geometry
    std::size_t belowHalf = 0, hidden = 0;
    Scalar layers = 0;             ///< foam height above the surface in median diameters
};

/// Free places for new balls, none overlapping another (random sequential
/// addition on a hash grid of cell 2 rMax): the scenes' feed and the soak's.
class FreePlaces
{
public:
    explicit FreePlaces(Scalar rMax) : cell_(2 * rMax) {}
    /// With the bubbles of b in place.
    FreePlaces(const Bubbles& b, Scalar rMax) : cell_(2 * rMax)
    {
        for (std::size_t i = 0; i < b.size(); ++i) add(b.x[i], b.r[i]);
    }
    void add(const Vec3& x, Scalar r)
    {
        grid_[key(x)].push_back(pts_.size());
        pts_.push_back({x, r});
    }
    bool free(const Vec3& x, Scalar r) const
    {
        bool any = false;
        forNear(x, [&](std::size_t, Scalar d, Scalar rm) { any = any || d < rm + r; });
        return !any;
    }
    /// Calls f(m, distance, radius) for every ball m whose centre lies in the
    /// grid cells next to x's: every one closer to x than a cell, 2 rMax.
    template <class F>
    void forNear(const Vec3& x, F f) const
    {
        const long i0 = idx(x[0]), j0 = idx(x[1]), k0 = idx(x[2]);
        for (long i = i0 - 1; i <= i0 + 1; ++i)
            for (long j = j0 - 1; j <= j0 + 1; ++j)
                for (long k = k0 - 1; k <= k0 + 1; ++k)
                {
                    auto it = grid_.find(pack(i, j, k));
                    if (it == grid_.end()) continue;
                    for (auto m : it->second) f(m, (pts_[m].first - x).norm(), pts_[m].second);
                }
    }

private:
    long idx(Scalar c) const { return long(std::floor(c / cell_)); }
    static std::uint64_t pack(long i, long j, long k)
    {
        return (std::uint64_t(i + (1 << 20)) << 42) | (std::uint64_t(j + (1 << 20)) << 21) | std::uint64_t(k + (1 << 20));
    }
    std::uint64_t key(const Vec3& x) const { return pack(idx(x[0]), idx(x[1]), idx(x[2])); }
    Scalar cell_;
    std::vector<std::pair<Vec3, Scalar>> pts_;
    std::unordered_map<std::uint64_t, std::vector<std::size_t>> grid_;
};

/// A scene being run: the foam, its fields and its bubble source.
class PaperSceneRun
{
public:
    PaperSceneRun(const PaperScene& scene, const Parameters& p, std::uint64_t seed);
    /// Advances one 30 Hz frame (feeding first, while the entry lasts; the
    /// rest phase turns bursting off).
    StepStats frame();
    bool resting() const { return frames_ >= entryFrames(); }
    long entryFrames() const;
    long frames() const { return frames_; }
    /// The checks of the current state; volumes: also the exact volumes
    /// (one geometry, not timed).
    FrameCheck check(bool volumes) const;
    const BubbleFoam& foam() const { return foam_; }
    const PaperScene& scene() const { return sc_; }

private:
    PaperScene sc_;
    BubbleFoam foam_;
    FlatLiquid liquid_;
    BoxContainer box_;
    std::uint64_t rng_;
    std::size_t fed_ = 0;
    long frames_ = 0;
    double uniform();
    Scalar radius();
    void release();
    void feed();
    template <class P>
    void place(P& placer, Scalar r, bool inLiquid, std::vector<Vec3>& x, std::vector<Scalar>& radii);
};

} // namespace froth
