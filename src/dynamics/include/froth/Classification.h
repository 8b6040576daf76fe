// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth dynamics — liquid / surface / air bubbles (method.md §4): a bubble is
// a liquid bubble if phi < -r; a surface bubble if -r <= phi <= r and some
// sample of phi < 0 on its sphere is not inside a neighbouring ball; else an
// air bubble.
#pragma once

#include <vector>

#include "froth/Forces.h"
#include "froth/Sampling.h"

namespace froth {

/// Fixed, nearly uniform unit directions (Fibonacci sphere).
std::vector<Vec3> sphereDirections(int n);

/// True if point p lies inside (or on) one of the neighbouring balls of i.
bool coveredByNeighbour(const Bubbles& b, const Adjacency& adj, std::size_t i, const Vec3& p);

/// Classifies every bubble and computes the surface weight (Forces.h).
/// Only bubbles with |phi| <= r are sampled on their spheres, in one batch
/// of liquid queries, or from each centre's tangent plane (s.phi, s.gradPhi)
/// when tangentPlane is set.
/// exposedToAir[i]: a sample with phi > 0 is not covered (used by bursting;
/// set for sampled bubbles only, see exposedToAir()).
void classify(const Bubbles& b, const Adjacency& adj, const LiquidField* liquid,
              const std::vector<Vec3>& directions, BubbleSamples& s,
              std::vector<BubbleClass>& cls, std::vector<std::uint8_t>& exposedToAir,
              bool tangentPlane = false);

/// Whether bubble i (not a liquid bubble) has an uncovered sample in the air:
/// it is on the boundary of its cluster and bursts rather than coalesces.
bool exposedToAir(const Bubbles& b, const Adjacency& adj, const BubbleSamples& s,
                  const std::vector<Vec3>& directions,
                  const std::vector<std::uint8_t>& sampledExposed, std::size_t i);

} // namespace froth
