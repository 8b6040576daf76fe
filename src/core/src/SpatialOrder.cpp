// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
#include <froth/SpatialOrder.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>

#include <numeric>

namespace froth {

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;

} // namespace

std::vector<std::int32_t> spatialOrder(const std::vector<Eigen::Vector3d>& x)
{
    std::vector<K::Point_3> p(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) p[i] = K::Point_3(x[i].x(), x[i].y(), x[i].z());
    // std::size_t: the key type of CGAL's pointer property map.
    std::vector<std::size_t> sorted(x.size());
    std::iota(sorted.begin(), sorted.end(), std::size_t(0));
    typedef CGAL::Spatial_sort_traits_adapter_3<K, CGAL::Pointer_property_map<K::Point_3>::type> Traits;
    CGAL::hilbert_sort(sorted.begin(), sorted.end(), Traits(CGAL::make_property_map(p)), CGAL::Hilbert_sort_median_policy());
    return std::vector<std::int32_t>(sorted.begin(), sorted.end());
}

bool isIdentity(const std::vector<std::int32_t>& order)
{
    for (std::size_t k = 0; k < order.size(); ++k)
        if (order[k] != std::int32_t(k)) return false;
    return true;
}

} // namespace froth
