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

#include "froth/CpuClones.h"
#include "froth/Forces.h"

namespace froth {

namespace {
// K1(a) / K1(b), kb = K1(b) when b < 600. Past x ~ 700 K1 underflows and
// libstdc++'s cyl_bessel_k divides by zero (a trapped FPE under OpenFOAM):
// beyond 600 the asymptote K1(x) ~ sqrt(pi / 2x) e^-x, within 3 / 8x.
Scalar besselK1Ratio(Scalar a, Scalar b, Scalar kb)
{
    if (a < 600 && b < 600) return std::cyl_bessel_k(1.0, a) / kb;
    return std::sqrt(b / a) * std::exp(std::min(b - a, Scalar(50)));
}
} // namespace

FROTH_CPU_CLONES void addWeakInteraction(const ForceInput& in, ForceAccumulator& out)
{
    const Bubbles& b = in.b;
    const auto& w = in.s.surfaceWeight;
    const Scalar lc = in.p.capillaryLength, rr = in.p.referenceRadius;
    const Scalar Vhalf = 2.0 / 3.0 * pi * rr * rr * rr;
    const Scalar scale = in.p.weakAttraction / (Vhalf * Vhalf);
    const Scalar xRef = 2 * rr / lc, kRef = xRef < 600 ? std::cyl_bessel_k(1.0, xRef) : 0;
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
        const Scalar F = scale * wij * Wij * besselK1Ratio(std::max(len, 1e-2 * lc) / lc, xRef, kRef);
        out.f[i] += F * (d / len);
        out.f[j] -= F * (d / len);
    }
}

} // namespace froth
