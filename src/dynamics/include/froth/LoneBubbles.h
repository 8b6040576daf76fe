// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth dynamics — lone bubbles (multirate stepping, method.md §5).
//
// Most of a rising swarm is lone bubbles in the liquid: nothing within
// reach over an advance, only drag, buoyancy, gravity and, once at the
// surface, the meniscus acting.  Such a bubble needs neither a power cell
// nor a place in the coupled solve, and the step it needs (small while it
// crosses the surface, a whole sub-step deep in the liquid) is its own.  The
// foam splits them off at each of its sub-steps (findLoneBubbles) and
// advances each with its own backward-Euler steps under the forces of
// Forces.h with no neighbours (advanceLoneBubbles); the rest, the foam
// proper, steps together.  A bubble is lone when no other bubble, and no
// wall, can come within touch of it during the sub-step: over dt each
// bubble's velocity goes from v towards its steady value (terminal rise
// plus the liquid's velocity while it stays in the liquid, the liquid's
// otherwise), so it sweeps a capsule around the segment of its mean motion;
// two bubbles whose capsules miss each other cannot meet.  Where floating
// bubbles attract (the weak interaction), only bubbles that stay in the
// liquid can be lone.
#pragma once

#include <vector>

#include "froth/Bubbles.h"
#include "froth/Parameters.h"
#include "froth/Sampling.h"

namespace froth {

/// Flags the lone bubbles (1) of b for an advance of dt.  phi (may be
/// empty: no liquid), wall (may be empty: no walls) and u (may be empty:
/// still) are sampled at the centres.
std::vector<std::uint8_t> findLoneBubbles(const Bubbles& b, const Parameters& p, const std::vector<Scalar>& phi,
                                          const std::vector<Scalar>& wall, const std::vector<Vec3>& u, Scalar dt);

/// The bubbles of b that nothing else can reach over an advance of dt, in
/// groups: group[i] is the same for the members of one connected component
/// of meeting capsules (its smallest index), when every member is a
/// candidate for being lone (findLoneBubbles' test without the others) and
/// there are at most maxGroup of them; -1 for every other bubble.  A group
/// of one is a lone bubble; a larger one, a cluster that can take its own
/// steps as a foam of its own.  maxGroup 1: findLoneBubbles.
std::vector<std::int32_t> findApartGroups(const Bubbles& b, const Parameters& p, const std::vector<Scalar>& phi,
                                          const std::vector<Scalar>& wall, const std::vector<Vec3>& u, Scalar dt,
                                          std::size_t maxGroup);

struct LoneReport
{
    std::size_t bubbles = 0; ///< lone bubbles advanced
    std::size_t steps = 0;   ///< their own steps, summed
    int rounds = 0;          ///< the most steps one of them took
};

/// Advances every bubble of lone by dt, each with its own steps (at most
/// p.maxStep; along the surface normal at most the distance to the surface
/// band plus maxDisplacement radii, as in StepLimits).  Ages count out of the liquid.  No bursting here.
LoneReport advanceLoneBubbles(Bubbles& lone, const Parameters& p, const LiquidField* liquid, const SolidField* solid,
                              Scalar dt, const std::vector<Vec3>* flow = nullptr);

} // namespace froth
