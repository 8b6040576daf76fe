// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
#include "froth/VolumeCorrection.h"

#include <algorithm>
#include <cmath>

namespace froth {

VolumeError volumeError(const Bubbles& b, const Topology& t, const std::vector<Scalar>& factor)
{
    VolumeError e;
    if (!t.hasVolumes || b.empty()) return e;
    for (std::size_t i = 0; i < b.size(); ++i)
    {
        const Scalar err = std::abs(factor[i] * t.volumes[i] - b.V0[i]) / b.V0[i];
        e.max = std::max(e.max, err);
        e.mean += err;
    }
    e.mean /= b.size();
    return e;
}

void correctVolumes(Bubbles& b, const Topology& t, const std::vector<Scalar>& factor, Scalar gammaH)
{
    const Scalar gh = std::min<Scalar>(1, std::max<Scalar>(0, gammaH));
    const Scalar lo = 1 / maxVolumeRatioRoot, hi = maxVolumeRatioRoot;
    for (std::size_t i = 0; i < b.size(); ++i)
    {
        const Scalar V = factor[i] * t.volumes[i];
        // V = 0 (hidden): grow by the bound, never divide by zero.
        const Scalar q = V > 0 ? std::clamp(std::cbrt(b.V0[i] / V), lo, hi) : hi;
        // The ball stays within [0.5, 2.5] of the volume-equivalent radius:
        // a hidden bubble grows until it shows, not without bound.
        const Scalar req = std::cbrt(3 * b.V0[i] / (4 * 3.14159265358979323846));
        b.r[i] = std::clamp(b.r[i] * (1 + gh * (q - 1)), 0.5 * req, maxRadiusFactor * req);
    }
}

} // namespace froth
