// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth — the foam as a surface mesh, for rendering.
//
// The boundary of every bubble's region B_i ∩ P_i (ball ∩ power cell), in
// two kinds of faces:
//
//   outer surface  the sphere of B_i inside P_i.  On that sphere pow_i = 0,
//                  so a point is in P_i iff pow_j >= 0 for every j: the part
//                  of the sphere outside all other balls (the boundary of the
//                  union of the balls).  An icosphere per bubble, clipped by
//                  the power planes of its Delaunay neighbours; the cut
//                  vertices are moved onto the circle where the plane meets
//                  the sphere (onto the sphere along the line of two planes
//                  where two cuts meet), so that the cap ends where its films
//                  begin.
//   film           the power face of a contact inside its lens
//                  (PowerDiagram::filmPolygons), shared by the two bubbles.
//
// A film smaller than the bubble's triangles may cut no vertex of its
// icosphere: the sphere then runs on over it (a finer level cuts it).
//
//     froth::PowerDiagram pd;
//     pd.build(centres, radii);
//     pd.computeContacts();
//     froth::SurfaceOptions opt;                  // opt.level = 2: 320 triangles a sphere
//     froth::FoamSurface s = froth::foamSurface(pd, centres, radii, opt);
//     froth::writePly(std::ofstream("foam.ply", std::ios::binary), s, ids);
#pragma once

#include <froth/PowerDiagram.h>

#include <cstddef>
#include <cstdint>
#include <ostream>
#include <vector>

#include <Eigen/Core>

namespace froth {

/// Faces in CSR form: face k has the points index[offsets[k] .. offsets[k+1]),
/// counter-clockwise seen from outside bubble[k] (a film: from bubble[k]
/// towards other[k]).  Outer surfaces are triangles, films convex polygons.
struct FoamSurface
{
    std::vector<double> xyz; // 3 per point
    std::vector<std::int64_t> offsets{0};
    std::vector<std::int32_t> index;
    /// The bubble of each face (of a film: the smaller index).
    std::vector<std::int32_t> bubble;
    /// The other bubble of a film, -1 on an outer surface.
    std::vector<std::int32_t> other;

    std::size_t numPoints() const { return xyz.size() / 3; }
    std::size_t numFaces() const { return bubble.size(); }
    bool isFilm(std::size_t k) const { return other[k] >= 0; }
};

struct SurfaceOptions
{
    /// Icosphere subdivisions of every bubble: 20 * 4^level triangles
    /// (0: 20, 1: 80, 2: 320, 3: 1280), 0 .. 6.
    int level = 2;
    /// Per bubble, instead of `level` (empty: `level` for all).
    std::vector<int> levels;
    /// Largest sagitta of the films' arc chords (absolute length); 0: the
    /// sagitta of the icosphere's edges on a bubble of mean radius.
    double filmTolerance = 0.0;
};

/// The surface of the foam whose power diagram is pd (built from these
/// centres and radii, contacts computed).  Bad input (sizes, levels, a
/// diagram of another foam) throws std::invalid_argument.
FoamSurface foamSurface(const PowerDiagram& pd, const std::vector<Eigen::Vector3d>& centres,
                        const std::vector<double>& radii, const SurfaceOptions& options);

/// Binary little-endian PLY (Blender, ParaView, MeshLab read it): the points,
/// and per face its vertex list, `bubble` and `other` (ids[] of the bubble
/// indices, or the indices when ids is empty; -1: none) and `film` (0 outer
/// surface, 1 film).
void writePly(std::ostream& os, const FoamSurface& surface, const std::vector<std::int64_t>& ids = {});

/// Area of face k (fan of triangles).
double faceArea(const FoamSurface& surface, std::size_t k);

} // namespace froth
