// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth dynamics — volume correction (method.md §6):
//     r_i <- r_i (1 + gamma h ((V0_i / V_i)^(1/3) - 1)),
// gamma h clamped to 1 and the ratio clamped so that a hidden bubble
// (V_i = 0) grows by a bounded factor instead of blowing up.
#pragma once

#include <vector>

#include "froth/Topology.h"

namespace froth {

struct VolumeError
{
    Scalar max = 0, mean = 0;
};

/// Relative error |f_i V_i - V0_i| / V0_i, f_i the solid factor per bubble.
VolumeError volumeError(const Bubbles& b, const Topology& t, const std::vector<Scalar>& factor);

/// One correction pass on the radii (needs t.hasVolumes).
void correctVolumes(Bubbles& b, const Topology& t, const std::vector<Scalar>& factor, Scalar gammaH);

/// Bound on the per-pass cube-root ratio (a radius changes by at most 25 %
/// per pass).
constexpr Scalar maxVolumeRatioRoot = 1.25;
/// Bound on a radius, in volume-equivalent radii (a dry close-packed foam
/// needs ~1.8).
constexpr Scalar maxRadiusFactor = 2.5;

} // namespace froth
