// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth — the CGAL types behind PowerDiagram (private to the core: includers
// of <froth/PowerDiagram.h> never see CGAL).
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Triangulation_cell_base_3.h>
#include <CGAL/Regular_triangulation_vertex_base_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <cstddef>
#include <cstdint>

namespace froth {
namespace cgal {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Weighted_point_3 Weighted_point;

struct VertexInfo
{
    std::int32_t id;  // bubble index
    std::int32_t seq; // position in the vertex container (cache-friendly scratch index)
};

// Per-cell flags.  Bit 0: the cell is in the alpha complex (its orthocentre
// lies inside the balls).  Bit 1 + f: facet f (opposite vertex f) is a
// candidate of the complex seen from this cell (not attached by vertex f, its
// own orthocentre inside the balls).  Bit hullShift + f: facet f is on the
// convex hull.  Bit parityShift: parity of the last contact sweep that
// visited the cell.
typedef std::uint32_t CellInfo;
constexpr int hullShift = 5;
constexpr std::uint32_t hullMask = 0xFu << hullShift;
constexpr int parityShift = 9;

typedef CGAL::Regular_triangulation_vertex_base_3<K> Vb0;
typedef CGAL::Triangulation_vertex_base_with_info_3<VertexInfo, K, Vb0> Vb1;

// A vertex with CGAL's time stamp.  Without one CGAL hashes and orders vertex
// handles by address: its vertex removal fills the hole in the order of a
// hash map keyed by them, so the cells' storage order, and with it the
// round-off of every sweep, would change with the heap's addresses from run
// to run.  With the stamp (the order of creation) a run repeats bit for bit.
template <class VbBase>
class Vertex_base_with_time_stamp : public VbBase
{
public:
    typedef typename VbBase::Cell_handle Cell_handle;
    typedef typename VbBase::Point Point;
    typedef CGAL::Tag_true Has_timestamp;

    template <typename TDS2>
    struct Rebind_TDS
    {
        typedef typename VbBase::template Rebind_TDS<TDS2>::Other Vb2;
        typedef Vertex_base_with_time_stamp<Vb2> Other;
    };

    Vertex_base_with_time_stamp() : VbBase() {}
    Vertex_base_with_time_stamp(const Point& p) : VbBase(p) {}
    Vertex_base_with_time_stamp(const Point& p, Cell_handle c) : VbBase(p, c) {}
    Vertex_base_with_time_stamp(Cell_handle c) : VbBase(c) {}

    std::size_t time_stamp() const { return timeStamp_; }
    void set_time_stamp(std::size_t ts) { timeStamp_ = ts; }

private:
    std::size_t timeStamp_ = std::size_t(-1);
};

typedef Vertex_base_with_time_stamp<Vb1> Vb;

// CGAL's regular cell base keeps a std::list of hidden points in every cell
// even when its policy discards them (24 bytes of 104).  Hidden bubbles are
// found from the vertex infos, so this base stores no list: the same
// interface with an always empty range, and the cell flags in the space.
template <class GT, class Cb = CGAL::Triangulation_cell_base_3<GT>>
class Regular_cell_base_without_hidden_points : public Cb
{
public:
    typedef typename Cb::Vertex_handle Vertex_handle;
    typedef typename Cb::Cell_handle Cell_handle;
    typedef GT Geom_traits;
    typedef typename GT::Point_3 Point_3;
    typedef typename GT::Weighted_point_3 Point;
    typedef Point* Point_iterator;
    typedef const Point* Point_const_iterator;
    typedef CGAL::Tag_false Hidden_points_memory_policy;

    template <typename TDS2>
    struct Rebind_TDS
    {
        typedef typename Cb::template Rebind_TDS<TDS2>::Other Cb2;
        typedef Regular_cell_base_without_hidden_points<GT, Cb2> Other;
    };

    Regular_cell_base_without_hidden_points() : Cb() {}
    Regular_cell_base_without_hidden_points(Vertex_handle v0, Vertex_handle v1, Vertex_handle v2, Vertex_handle v3)
        : Cb(v0, v1, v2, v3)
    {
    }
    Regular_cell_base_without_hidden_points(Vertex_handle v0, Vertex_handle v1, Vertex_handle v2, Vertex_handle v3,
                                            Cell_handle n0, Cell_handle n1, Cell_handle n2, Cell_handle n3)
        : Cb(v0, v1, v2, v3, n0, n1, n2, n3)
    {
    }

    Point_iterator hidden_points_begin() { return nullptr; }
    Point_iterator hidden_points_end() { return nullptr; }
    Point_const_iterator hidden_points_begin() const { return nullptr; }
    Point_const_iterator hidden_points_end() const { return nullptr; }
    void hide_point(const Point&) {}
    void unhide_point(Point_iterator) {}

    template <typename GT_>
    Point_3 weighted_circumcenter(const GT_& gt) const
    {
        return gt.construct_weighted_circumcenter_3_object()(this->vertex(0)->point(), this->vertex(1)->point(),
                                                             this->vertex(2)->point(), this->vertex(3)->point());
    }
    Point_3 weighted_circumcenter() const { return weighted_circumcenter(Geom_traits()); }

    const CellInfo& info() const { return info_; }
    CellInfo& info() { return info_; }

private:
    CellInfo info_ = 0;
};

typedef Regular_cell_base_without_hidden_points<K> Cb;
typedef CGAL::Triangulation_data_structure_3<Vb, Cb> Tds;
typedef CGAL::Regular_triangulation_3<K, Tds> Rt;

typedef Rt::Vertex_handle Vertex_handle;
typedef Rt::Cell_handle Cell_handle;

} // namespace cgal
} // namespace froth
