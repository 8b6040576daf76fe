// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth — Lawson's flips back to the regular triangulation after the points
// of a regular one moved a little (PowerDiagram::update).
//
// A creeping foam flips a share of its cells proportional to how far it
// creeps: the regular triangulation of a random foam is full of nearly
// co-spherical five-tuples, so that a thousandth of a radius already flips
// about one cell in a thousand.  Reinserting the vertices of those cells
// costs about twenty vertices' share of a rebuild each; a flip costs a few
// predicates.  The power function lifts the weighted points: every flip of a
// facet that is not locally regular lowers the lifted surface, so the flips
// cannot cycle; they can get stuck (a facet neither 2-3 nor 3-2 flippable,
// or a vertex that has become hidden and would need a 4-1 flip), and then
// the caller rebuilds.  Hull facets are not flipped: the caller checks the
// hull first, and interior flips do not change it.
#pragma once

#include "Triangulation.h"

#include <cstddef>
#include <vector>

namespace froth {
namespace cgal {

struct FlipReport
{
    bool regular = false; ///< every facet of the region is locally regular
    std::size_t flips = 0;
};

/// Flips, starting from the finite cells `suspects` (those whose facets may
/// not be locally regular), until every facet they and the flips' new cells
/// have is locally regular, or until `maxFlips` flips.  Every cell must be
/// positively oriented.  The triangulation stays valid whatever the result.
FlipReport flipToRegular(Rt& rt, const std::vector<Cell_handle>& suspects, std::size_t maxFlips);

} // namespace cgal
} // namespace froth
