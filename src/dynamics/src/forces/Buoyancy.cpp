// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Buoyancy (method.md §4.4): f = -rho_l V_sub g on the submerged part of the
// ball, so that the force is continuous as a bubble crosses the surface.
#include "froth/Forces.h"

namespace froth {

void addBuoyancy(const ForceInput& in, ForceAccumulator& out)
{
    for (std::size_t i = 0; i < in.b.size(); ++i)
    {
        const Scalar s = in.s.submerged[i];
        if (s > 0) out.f[i] -= in.p.rhoLiquid * in.volume[i] * s * in.p.g;
    }
}

} // namespace froth
