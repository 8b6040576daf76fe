// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Solid attraction (method.md §4.7): f = -beta grad(psi) / |psi| on surface
// bubbles near a solid.  |psi| is regularised as sqrt(psi^2 + r^2) (no
// singularity at the wall) and the force fades smoothly to zero at
// psi = range (no jump when a bubble enters the range).  Explicit.
#include "froth/Forces.h"

namespace froth {

void addSolidAttraction(const ForceInput& in, ForceAccumulator& out)
{
    const Scalar beta = in.p.solidAttraction, range = in.p.solidAttractionRange;
    for (std::size_t i = 0; i < in.b.size(); ++i)
    {
        const Scalar w = in.s.surfaceWeight[i];
        const Scalar psi = in.s.psi[i];
        if (w <= 0 || !(psi < range)) continue;
        const Scalar fade = psi > 0 ? (1 - psi / range) * (1 - psi / range) : 1;
        const Scalar r = in.b.r[i];
        out.f[i] -= beta * w * fade / std::sqrt(psi * psi + r * r) * in.s.gradPsi[i];
    }
}

} // namespace froth
