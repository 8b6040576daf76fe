// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth — the state behind froth::PowerDiagram (pimpl), shared by its
// translation units:
//
//   PowerDiagram.cpp        build, update and the certificate of regularity;
//   PowerDiagramSweeps.cpp  the sweeps over the cells: contacts, volumes, film areas;
//   PowerDiagramFilms.cpp   film polygons;
//   CellKernels.h           what one tetrahedron contributes.
#pragma once

#include <froth/PowerDiagram.h>

#include "EdgeTable.h"
#include "Triangulation.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace froth {

using cgal::Cell_handle;
using cgal::Rt;
using cgal::Vertex_handle;
using cgal::Weighted_point;

struct SweepOut;

struct PowerDiagram::Impl
{
    Rt rt;
    std::size_t n = 0;
    std::vector<Vertex_handle> vertexOfSeq;
    std::vector<std::int32_t> idOfSeq; // bubble of each vertex (no pointer chase in the per-edge loops)
    std::vector<double> radius; // by seq
    std::vector<std::int32_t> hidden;
    std::vector<BubblePair> duplicates; // (hidden, kept)

    EdgeTable edges;
    std::vector<std::int32_t> slotContact; // slot -> contact index or -1
    bool haveContacts = false, haveVolumes = false, haveFilms = false;
    std::uint32_t sweeps = 0; // contact sweeps so far (parity marks visited cells)
    int threads = 1;          // threads of a sweep (1 or 2)
    bool inputOrder = false;  // seq in bubble order, not the vertex container's
    std::vector<Cell_handle> cells; // finite cells in vertex-memory order (dimension 3)
    std::vector<Cell_handle> infiniteCells; // cells on the infinite vertex (dimension 3)
    std::vector<std::int32_t> seqOfBubble;  // bubble -> seq, -1 if hidden
    bool built = false;
    std::size_t repairs = 0; // vertices the last update() reinserted
    std::size_t flips = 0;   // flips the last update() made
    int failures = 0, wait = 0; // failed updates in a row; updates to rebuild straight away
    // update()'s scratch, kept to avoid allocations per step
    std::vector<Weighted_point> oldPoints;
    std::vector<std::uint8_t> sentBack;
    std::vector<std::int32_t> moved;
    std::vector<Cell_handle> work;
    std::vector<Cell_handle> suspects; // cells to flip
    std::vector<double> slotFilms;     // film sums by edge slot (films in the contacts' sweep)
    std::vector<std::int32_t> insertion; // the last sorted build's insertion order (bubble indices)
    int reuses = 0;                      // builds in that order since
    std::vector<BubblePair> contacts, weak;
    std::vector<double> volumes, films;

    void clearResults()
    {
        haveContacts = haveVolumes = haveFilms = false;
        contacts.clear();
        weak.clear();
        volumes.clear();
        films.clear();
        slotContact.clear();
    }

    template <bool Contacts, bool Volumes, bool Films>
    void sweep3();
    template <bool Contacts, bool Volumes, bool Films>
    void sweepRange(const Cell_handle* begin, const Cell_handle* end, std::uint32_t parity, bool threaded,
                    SweepOut& out);
    void collectCells(bool clearFlags);
    template <bool Contacts, bool Volumes, bool Films>
    void sweepLow();
    void hullWedges(std::vector<double>* acc, bool withFilms);
    void emitContacts();
    // Local regularity of a cell with its vertices at their current points:
    // `regular`, `inverted`, or the facet (0-3) that is not locally regular.
    static constexpr int regular = -2, inverted = -1;
    int failingFacet(Cell_handle c, bool once) const;
    // update() with another set of bubbles: false when a rebuild is cheaper.
    bool changeBubbles(std::size_t nNew, const std::int32_t* previous);
    void remap(std::size_t nBubbles, bool fresh);
    void findDuplicates(const double* x, const double* y, const double* z, const double* r);
    void finishVolumes(const std::vector<double>& acc, const std::vector<std::int32_t>& negA);

    template <bool Contacts, bool Volumes, bool Films>
    void run()
    {
        if (Contacts) edges.reset(vertexOfSeq.size());
        if (rt.dimension() == 3)
            sweep3<Contacts, Volumes, Films>();
        else
            sweepLow<Contacts, Volumes, Films>();
    }
};

} // namespace froth
