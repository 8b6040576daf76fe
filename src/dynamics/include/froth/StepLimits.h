// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth dynamics — how far a step may move the foam (method.md §5, adaptive
// step).  What a step must not do is let two neighbours pass through each
// other or a contact change go unnoticed, or a centre cross the liquid
// surface or a wall unseen.  So the limits are on
//   - the relative motion of every pair of Delaunay neighbours.  For a
//     contact, along and across the line of centres n:
//         (h v_n / a_n)^2 + (h v_t / a_t)^2 <= 1,
//         a_n = maxDisplacement min(r_i, r_j) + gap_ij,
//         a_t = maxDisplacement (r_i + r_j) / 2:
//     the gap changes the films steeply, so its change is limited by the
//     smaller bubble; a slip turns the line of centres by h v_t / (r_i + r_j),
//     at most maxDisplacement / 2 (a small bubble sliding over a large one
//     meets its other neighbours through their own pairs).  Equal bubbles:
//     h |v_i - v_j| <= maxDisplacement r.  For neighbours apart, only the speed at which they
//     close in counts (one sliding past another cannot pass through it),
//     gap_ij = max(0, |x_i - x_j| - r_i - r_j) (two bubbles may close their
//     gap and overlap by maxDisplacement radii in one step: a raft that
//     moves as one is not limited, an arriving bubble arrives);
//   - the motion normal to the liquid surface and to the walls:
//         h |v_i . n| <= maxDisplacement r_i + max(0, dist_i - r_i)
//     (a bubble may reach the surface band and enter it by maxDisplacement
//     radii; the surface friction looks ahead over the step and holds it);
// and not on the absolute displacement of any bubble.  A lone bubble in the
// liquid has no limit but maxStep.
#pragma once

#include <initializer_list>
#include <vector>

#include "froth/LinearSystem.h"
#include "froth/Topology.h"

namespace froth {

class StepLimits
{
public:
    /// The constraints of the current geometry and samples.
    /// pinned (empty, or one per bubble): bubbles whose motion is given;
    /// nothing limits a pair of two of them or their crossings.
    void build(const Bubbles& b, const Topology& t, const BubbleSamples& s, Scalar maxDisplacement,
               const std::vector<std::uint8_t>& pinned = {});
    /// Whether every constraint holds, scaled by target, for a step of h at
    /// the velocities v + w dv (dv: 3n, a velocity change that scales with h).
    /// prediction: the contacts only (the next step's prediction: a longer
    /// step holds an arriving bubble earlier, by the film friction's
    /// look-ahead at the surface and between approaching neighbours, so its
    /// present speed says little).
    bool fits(const std::vector<Vec3>& v, const Vector& dv, Scalar w, Scalar h, Scalar target, bool prediction = false) const;
    /// The largest candidate c (descending) for which fits(v, dv, c w, c h,
    /// target); the last candidate if none.
    Scalar factor(const std::vector<Vec3>& v, const Vector& dv, Scalar w, Scalar h, Scalar target,
                  std::initializer_list<Scalar> candidates, bool prediction = false) const;
    /// The bubbles of the constraints that a step of h at v + w dv breaks
    /// (scaled by target): marked 1 in mark (one per bubble); their number.
    std::size_t failing(const std::vector<Vec3>& v, const Vector& dv, Scalar w, Scalar h, Scalar target,
                        bool prediction, std::vector<std::uint8_t>& mark) const;
    /// The largest candidate c (descending) for which a step of c h at
    /// v + c w dv breaks the constraints of at most maxBubbles bubbles.
    Scalar factorAllowing(const std::vector<Vec3>& v, const Vector& dv, Scalar w, Scalar h, Scalar target,
                          std::initializer_list<Scalar> candidates, bool prediction, std::size_t maxBubbles) const;
    bool empty() const { return pairs_.empty() && normals_.empty(); }

private:
    bool breaks(const std::vector<Vec3>& v, const Vector& dv, Scalar w, Scalar h, Scalar target, bool prediction,
                std::vector<std::uint8_t>* mark, std::size_t* count) const;
    struct Pair { std::int32_t i, j; Scalar allowance, slip; bool contact; Vec3 n; }; // n: x_i - x_j, unit
    struct Normal { std::int32_t i; Vec3 n; Scalar allowance; };
    std::vector<Pair> pairs_;
    std::vector<Normal> normals_;
};

} // namespace froth
