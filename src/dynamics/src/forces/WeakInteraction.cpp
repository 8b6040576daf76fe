// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Weak interaction (method.md §4.2): surface bubbles that are Delaunay
// neighbours without a film attract, f_i = alpha sin(theta_ij) (x_j - x_i)/|x_j - x_i|,
// sin(theta_ij) = r_j / |x_i - x_j| (capped at 1).  Explicit.  Scaled by both
// surface weights so that it fades as a bubble leaves the surface class.
#include "froth/CpuClones.h"
#include "froth/Forces.h"

namespace froth {

FROTH_CPU_CLONES void addWeakInteraction(const ForceInput& in, ForceAccumulator& out)
{
    const Bubbles& b = in.b;
    const auto& w = in.s.surfaceWeight;
    for (const auto& [i, j] : in.topo.weakNeighbours)
    {
        const Scalar wij = w[i] * w[j];
        if (wij <= 0) continue;
        const Vec3 d = b.x[j] - b.x[i];
        const Scalar len = d.norm();
        if (!(len > 0)) continue;
        const Vec3 n = d / len;
        out.f[i] += in.p.weakAttraction * wij * std::min<Scalar>(1, b.r[j] / len) * n;
        out.f[j] -= in.p.weakAttraction * wij * std::min<Scalar>(1, b.r[i] / len) * n;
    }
}

} // namespace froth
