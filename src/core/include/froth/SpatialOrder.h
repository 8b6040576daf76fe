// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth — a spatial order of the bubbles, for memory locality.
//
// Every per-contact loop (forces, assembly, the matrix product, adjacency)
// reads the state of both bubbles of a pair.  Bubbles stored in the order
// they were injected put the two anywhere in memory; stored along a Hilbert
// curve, the neighbours of a bubble are mostly a few entries away.  On the
// step benchmark (random injection order) it pays at 100K and more bubbles,
// nothing where the state fits in cache (doc/speed-vs-error.md).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace froth {

/// The indices 0..n-1 of the centres x along a Hilbert curve (CGAL's
/// hilbert_sort, median policy: no random draw, so replicas that hold the
/// same foam in the same order agree).  order[k] is the bubble to store at k.
std::vector<std::int32_t> spatialOrder(const std::vector<Eigen::Vector3d>& x);

/// True if order is 0, 1, .. n-1.
bool isIdentity(const std::vector<std::int32_t>& order);

/// Stores a[order[k]] at k, for every k (order: a permutation of the indices of a).
template <class T>
void applyOrder(std::vector<T>& a, const std::vector<std::int32_t>& order)
{
    std::vector<T> p(a.size());
    for (std::size_t k = 0; k < order.size(); ++k) p[k] = a[std::size_t(order[k])];
    a.swap(p);
}

} // namespace froth
