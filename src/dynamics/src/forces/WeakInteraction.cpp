// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Weak interaction (method.md §4.2): surface bubbles that are Delaunay
// neighbours without a film attract by the flotation (lateral capillary)
// force of their menisci, each pressing on the surface with the buoyancy of
// its submerged part W_i = rho_l g s_i V_i:
//     F_ij = W_i W_j K1(d / l_c) / (2 pi sigma l_c)
// (Kralchevsky & Nagayama), scaled so that two reference bubbles at contact
// feel alpha.  Equal and opposite: a pair cannot propel itself (the paper's
// alpha r_j / d on i and alpha r_i / d on j does, when r_i != r_j).
// Explicit.  Scaled by both surface weights so that it fades as a bubble
// leaves the surface class.
#include <cmath>

#include "froth/BesselK1.h"
#include "froth/CpuClones.h"
#include "froth/Forces.h"

namespace froth {


FROTH_CPU_CLONES void addWeakInteraction(const ForceInput& in, ForceAccumulator& out)
{
    const Bubbles& b = in.b;
    const auto& w = in.s.surfaceWeight;
    const Scalar lc = in.p.capillaryLength, rr = in.p.referenceRadius;
    const Scalar Vhalf = 2.0 / 3.0 * pi * rr * rr * rr;
    const Scalar scale = in.p.weakAttraction / (Vhalf * Vhalf);
    const Scalar xRef = 2 * rr / lc;
    for (const auto& [i, j] : in.topo.weakNeighbours)
    {
        const Scalar wij = w[i] * w[j];
        if (wij <= 0) continue;
        const Vec3 d = b.x[j] - b.x[i];
        const Scalar len = d.norm();
        if (!(len > 0)) continue;
        const Scalar Wij = in.s.submerged[i] * in.volume[i] * in.s.submerged[j] * in.volume[j];
        // K1(x) ~ 1/x as x -> 0; bubbles closer than a hundredth of l_c are
        // in contact anyway (films, not menisci).
        const Scalar F = scale * wij * Wij * besselK1Ratio(std::max(len, 1e-2 * lc) / lc, xRef);
        out.f[i] += F * (d / len);
        out.f[j] -= F * (d / len);
    }
}

} // namespace froth
