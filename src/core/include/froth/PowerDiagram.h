// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth — the power diagram of a bubble foam.
//
// Bubbles are balls B_i = B(x_i, r_i).  Their power (weighted Voronoi)
// diagram uses pow(x, i) = |x - x_i|^2 - r_i^2; its dual is CGAL's
// Regular_triangulation_3 (EPICK, weight r_i^2).  From it this class derives,
// as flat arrays ready for a solver:
//
//   contacts        Delaunay edges of the alpha complex at alpha = 0: the
//                   power face of (i, j) meets the lens B_i ∩ B_j (a film);
//   weak neighbours the other finite Delaunay edges;
//   hidden bubbles  weighted points without a power cell (no vertex: nested
//                   in others, or duplicate centres with equal radius);
//   volumes         vol(B_i ∩ P_i), exact (closed forms, no quadrature);
//   film areas      area(power face ∩ lens), one per contact;
//   film polygons   the same regions as polygons, arcs tessellated, on request.
//
// The header does not include CGAL: the triangulation lives behind a pimpl so
// that the OpenFOAM function object compiles quickly.
//
// Typical use, once per time step:
//
//     froth::PowerDiagram pd;                       // keep it: buffers are reused
//     pd.build(n, x, y, z, r);                      // SoA centres and radii
//                                                   // (pd.update(...) on later steps)
//     pd.computeContactsAndVolumes();               // one sweep over the cells
//     for (froth::BubblePair c : pd.contacts()) ... // springs, films
//     for (froth::BubblePair w : pd.weakNeighbours()) ...
//     pd.volumes()[i]                               // exact vol(B_i ∩ P_i)
//     pd.hidden()                                   // bubbles without a cell
//     pd.computeFilmAreas(); pd.filmAreas()[k]      // optional, per contact
//     pd.filmPolygons(1e-3 * rMin)                  // optional, for rendering
//
// Hidden bubbles get volume 0 and appear in no pair: callers must find their
// overlaps another way (a neighbour query) and must not divide by their
// volume.  Every result is exact up to round-off (closed forms); sets of any
// dimension (0 to 3 affinely independent centres: collinear, coplanar) and
// degenerate ones (cospherical lattices, duplicate centres) are handled.
//
// Volumes are the geometric ones.  The paper doubles the measured volume of a
// bubble touching a solid wall; that is a dynamics-layer rule (it knows the
// walls) and is not applied here.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace froth {

/// A pair of bubble indices, i < j.  Standard layout: a std::vector<BubblePair>
/// is a flat int32 array (i0, j0, i1, j1, ...).
struct BubblePair
{
    std::int32_t i;
    std::int32_t j;
};

/// Film polygons in CSR form: polygon k has the points
/// xyz[3*offsets[k] .. 3*offsets[k+1]) (closed implicitly).  Polygon k belongs
/// to contacts()[k].
struct FilmPolygons
{
    std::vector<std::int64_t> offsets;
    std::vector<double> xyz;
    /// Exact area of each film from its clipped boundary (straight pieces and
    /// circular sectors, not the tessellation): a second, independent route
    /// to filmAreas().
    std::vector<double> area;
};

class PowerDiagram
{
public:
    PowerDiagram();
    ~PowerDiagram();
    PowerDiagram(PowerDiagram&&) noexcept;
    PowerDiagram& operator=(PowerDiagram&&) noexcept;
    PowerDiagram(const PowerDiagram&) = delete;
    PowerDiagram& operator=(const PowerDiagram&) = delete;

    /// Rebuilds the regular triangulation of the n balls (structure of
    /// arrays).  Radii must be >= 0 and finite, centres finite, and every
    /// coordinate and radius at most 1e50 in magnitude, with at least one
    /// of them at least 1e-35 (or all 0): else std::invalid_argument (the
    /// sweep's products of lengths would overflow or underflow).  Clears all
    /// derived results.
    void build(std::size_t n, const double* x, const double* y, const double* z, const double* r);
    void build(const std::vector<Eigen::Vector3d>& centres, const std::vector<double>& radii);

    /// The same n bubbles (same indices) at new centres and radii, a step
    /// later.  Keeps the triangulation: every vertex moves in place and the
    /// result is certified with CGAL's exact predicates (oriented cells,
    /// locally regular facets, convex hull, hidden bubbles still hidden).
    /// Facets that are not locally regular are flipped; where a cell is
    /// inverted or the hull is not convex, its vertices go back to their old
    /// points, and after the flips are removed and reinserted at the new ones
    /// (hidden bubbles that come out are inserted).  Rebuilds instead when the
    /// flips get stuck or more than 2.5 % of the vertices would have to move
    /// back (after two such updates in a row the next 1, 2, 4 .. 16 rebuild
    /// straight away), or
    /// for another n or a dimension below 3.  Returns true if the
    /// triangulation was kept (lastRepairs() says how many vertices were
    /// reinserted), false if it was rebuilt (then in the last build's
    /// insertion order, still spatially coherent, without sorting again).
    /// The results equal a fresh build's (round-off in the volumes aside).
    bool update(std::size_t n, const double* x, const double* y, const double* z, const double* r);
    bool update(const std::vector<Eigen::Vector3d>& centres, const std::vector<double>& radii);
    /// Forgets the failed updates so far: the next update tries.
    void forgetFailures();
    /// The same, for a set of bubbles that has changed since the last build
    /// or update: bubble i was that call's bubble previous[i], or is new
    /// (-1); that call's bubbles no entry names have left.  Those that left
    /// are removed, the others move as above, and the new ones are inserted
    /// (or hidden).  Rebuilds instead when more than 2.5 % of the bubbles
    /// leave or arrive (returns false then, as above).
    bool update(std::size_t n, const double* x, const double* y, const double* z, const double* r,
                const std::int32_t* previous);
    bool update(const std::vector<Eigen::Vector3d>& centres, const std::vector<double>& radii,
                const std::vector<std::int32_t>& previous);

    /// Classifies the Delaunay edges into contacts and weak neighbours.
    void computeContacts();
    /// Exact vol(B_i ∩ P_i) for every bubble (0 for hidden ones).
    void computeVolumes();
    /// Contacts and volumes in one sweep over the tetrahedra (cheaper than the
    /// two calls above).
    void computeContactsAndVolumes();
    /// Film area of every contact (runs computeContacts() if needed).
    void computeFilmAreas();
    /// Contacts, volumes and film areas in one sweep (the same results as
    /// computeContactsAndVolumes() then computeFilmAreas(), bit for bit).
    void computeContactsVolumesAndFilms();
    /// Film polygons of the contacts found by the last computeContacts() (or
    /// computeContactsAndVolumes()), arcs tessellated so that the sagitta of
    /// each chord is <= chordTolerance (absolute length).  On request only:
    /// it circulates around every contact edge.
    FilmPolygons filmPolygons(double chordTolerance) const;

    /// Threads of the sweeps over the tetrahedra (1 or 2; default 1, since
    /// the solver usually runs one MPI rank per core).  Results do not depend
    /// on it beyond round-off in the volume sums.
    void setThreads(int threads);

    /// Number the vertices for the sweeps (their scratch arrays, and the
    /// order of contacts() and weakNeighbours()) in the order of the input
    /// bubbles instead of CGAL's insertion order (a randomised one).  From
    /// the next build or update on.  Faster when the input is in a spatial
    /// order (the step's forces and assembly), slower when it is random (the
    /// geometry benchmark's sweep); doc/speed-vs-error.md has the figures.
    /// Default false.
    void setInputOrder(bool inputOrder);

    /// Vertices that the last update() removed and reinserted.
    std::size_t lastRepairs() const;
    /// Flips the last update() made to keep the triangulation regular.
    std::size_t lastFlips() const;

    std::size_t numBubbles() const;
    /// Dimension of the triangulation: -1 (no bubble) .. 3.
    int dimension() const;

    /// Bubbles without a power cell, ascending.  Duplicates of a kept bubble
    /// (same centre and radius) are among them.
    const std::vector<std::int32_t>& hidden() const;
    /// The hidden bubbles that duplicate a kept one (same centre and radius,
    /// merged by CGAL): pairs (hidden, kept), by hidden index.
    const std::vector<BubblePair>& duplicates() const;

    const std::vector<BubblePair>& contacts() const;
    const std::vector<BubblePair>& weakNeighbours() const;
    const std::vector<double>& volumes() const;
    /// Parallel to contacts().
    const std::vector<double>& filmAreas() const;

private:
    // build(); lastOrder: the same bubbles as the last build, moved: insert
    // them in that build's order instead of sorting them again.
    void rebuild(std::size_t n, const double* x, const double* y, const double* z, const double* r, bool lastOrder);
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace froth
