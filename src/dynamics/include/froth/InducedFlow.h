// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth dynamics — the liquid's flow around the bubbles that move through it
// (method.md §4.3, doc/parameters.md).  A bubble moving at w relative to the
// liquid pushes it aside as a sphere in potential flow does: at d from its
// centre the liquid moves at
//   u(d) = R^3 / (2 |d|^3) (3 (w·d̂) d̂ - w),   |d| >= R,
// the dipole of a sphere of radius R (Batchelor §6.8).  A smaller bubble
// nearby follows that flow, since its drag pulls it towards the liquid's
// velocity at its centre: a rising bubble carries the small ones ahead of it
// round its sides instead of ploughing them up, and the tiny ones drift back
// past it.  Wakes are not modelled; nor are walls' and the free surface's
// images (sources near the surface fade out instead).
#pragma once

#include <vector>

#include "froth/Bubbles.h"

namespace froth {

/// Beyond reachStart radii of its source the field fades smoothly to zero at
/// reachEnd (where it is below 1/64 of the source's w).
constexpr Scalar inducedFlowReachStart = 3, inducedFlowReachEnd = 4;

/// flow[i] = strength times the sum of the other bubbles' dipoles at bubble
/// i's centre.  Each source has R of its target volume V0 and w = v - u
/// (u: the liquid's velocity at the centres, empty for a still liquid).
/// Only a bubble deep in the liquid is a source: one whose centre is within
/// two radii of the surface has its dipole faded out linearly to none at
/// one radius below it, where the bubble breaks the surface (phi: the
/// signed distance of the centres to the liquid surface, negative in the
/// liquid; empty: all deep).  The unbounded liquid's dipole does not hold
/// there: the free surface's image changes it, and a floating bubble's
/// motion is the meniscus's.
/// Inside a source's sphere the field is the one on its surface.  Where the
/// dipoles' weights (R/d)^3 (faded) at a centre sum to W > 1 (a crowd, whose
/// superposed dipoles would outrun every bubble in it) the flow is their sum
/// over W, so that no flow is faster than its fastest source's w.
void inducedFlow(const Bubbles& b, const std::vector<Scalar>& phi, const std::vector<Vec3>& u, Scalar strength,
                 std::vector<Vec3>& flow);

} // namespace froth
