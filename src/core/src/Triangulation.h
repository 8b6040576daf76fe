// froth — the CGAL types behind PowerDiagram (private to the core: includers
// of <froth/PowerDiagram.h> never see CGAL).
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Regular_triangulation_cell_base_3.h>
#include <CGAL/Regular_triangulation_vertex_base_3.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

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
typedef CGAL::Triangulation_vertex_base_with_info_3<VertexInfo, K, Vb0> Vb;
// Hidden points are found from the vertex infos; keeping them per cell would
// only cost memory.
typedef CGAL::Regular_triangulation_cell_base_3<K, CGAL::Triangulation_cell_base_3<K>,
                                                CGAL::Discard_hidden_points>
    Cb0;
typedef CGAL::Triangulation_cell_base_with_info_3<CellInfo, K, Cb0> Cb;
typedef CGAL::Triangulation_data_structure_3<Vb, Cb> Tds;
typedef CGAL::Regular_triangulation_3<K, Tds> Rt;

typedef Rt::Vertex_handle Vertex_handle;
typedef Rt::Cell_handle Cell_handle;

} // namespace cgal
} // namespace froth
