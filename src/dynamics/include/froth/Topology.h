// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth dynamics — what the dynamics needs from the geometry (method.md §2–§3),
// and the geometry behind it.
#pragma once

#include <memory>
#include <vector>

#include "froth/Bubbles.h"

namespace froth {

/// Contacts (alpha-0 Delaunay edges), weak neighbours (the other Delaunay
/// edges), per-bubble volumes vol(B_i ∩ P_i) and hidden bubbles.  Pairs hold
/// indices into the Bubbles arrays, i < j.
struct Topology
{
    std::vector<std::pair<std::int32_t, std::int32_t>> contacts;
    std::vector<std::pair<std::int32_t, std::int32_t>> weakNeighbours;
    std::vector<Scalar> volumes;
    /// Film area of each contact (power face inside the lens; 0 for the
    /// contacts of hidden bubbles), when computed with the volumes.
    std::vector<Scalar> filmAreas;
    std::vector<std::int32_t> hidden;
    /// Weak neighbours that would touch within the step being taken: they
    /// carry the film friction already (froth::BubbleFoam sets them per step;
    /// the geometry leaves them empty).
    std::vector<std::pair<std::int32_t, std::int32_t>> approaching;
    bool hasVolumes = false;
    bool hasFilms = false;
    bool keptTriangulation = false; ///< the geometry moved last step's triangulation (not rebuilt)
    std::size_t repairs = 0;        ///< vertices it reinserted to do so
    void clear();
    /// The same topology after the bubbles moved to new indices: bubble i is
    /// now to[i].
    void renumber(const std::vector<std::int32_t>& to);
};

/// Computes a Topology for the current bubbles.
class Geometry
{
public:
    virtual ~Geometry() = default;
    /// withVolumes: also the exact volumes; withFilms (with volumes only):
    /// also the film areas.
    virtual void compute(const Bubbles& b, bool withVolumes, bool withFilms, Topology& t) = 0;
    /// An advance starts: what the geometry learnt of the last one (how
    /// often keeping its triangulation failed) goes, so that a restart
    /// from the state between two advances takes the same decisions.
    virtual void startAdvance() {}
};

/// The power diagram of the geometry core (froth/PowerDiagram.h).  Hidden
/// bubbles get contacts with every ball they overlap (neighbour query), so
/// they still feel forces.  keepTriangulation: while the bubbles stay the
/// same (same ids in the same order), move the triangulation from step to
/// step (PowerDiagram::update) instead of rebuilding it; results are the same.
std::unique_ptr<Geometry> makePowerDiagramGeometry(bool keepTriangulation = true);

/// Contacts from overlapping spheres (|x_i - x_j| < r_i + r_j) and weak
/// neighbours closer than twice that, with no power diagram, volumes or
/// films: the geometry of a fast region's own sub-steps, short enough that
/// the lens of a pair stands for its film (froth/BubbleFoam.h, multirate).
/// horizon: the time over which the bubbles will be asked for, moving
/// about at their velocities (the pairs within reach are searched along
/// those paths once; the results do not depend on it).
std::unique_ptr<Geometry> makeOverlapGeometry(Scalar horizon = 0);

/// Adjacency (CSR) of contacts plus weak neighbours, for classification and
/// topology changes.
struct Adjacency
{
    std::vector<std::int32_t> offset, index;
    void build(std::size_t n, const Topology& t, bool withWeak);
    std::size_t degree(std::size_t i) const { return offset[i + 1] - offset[i]; }
};

} // namespace froth
