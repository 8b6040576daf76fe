// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Drag (method.md §4.3): f = c_drag r^2 |u - v| (u - v), c_drag = pi/2 C_D rho_l,
// r the volume-equivalent radius of V0, faded by the submerged fraction.  Implicit in v:
// ∂f/∂v = -c (|w| I + w wᵀ/|w|), w = u - v, with |w| in the first term no
// less than the bubble's terminal velocity v_t.  Linearised at a bubble at
// rest the quadratic drag has no slope, and one step would accelerate it
// far past v_t (a step of 1/30 s to twice v_t at 0.4 mm); the steeper slope
// only damps the approach, since the force itself is exact, so the steady
// state is the same.
#include <algorithm>
#include <cmath>

#include "froth/Forces.h"

namespace froth {

void addDrag(const ForceInput& in, ForceAccumulator& out)
{
    const Bubbles& b = in.b;
    const Scalar cd = in.p.dragFactor();
    for (std::size_t i = 0; i < b.size(); ++i)
    {
        const Scalar s = in.s.submerged[i];
        if (s <= 0) continue;
        const Vec3 w = (in.s.hasVelocity ? in.s.u[i] : Vec3::Zero().eval()) - b.v[i];
        // The bubble's own size: the volume-equivalent radius, not the
        // power weight, which the volume correction moves off it in a cluster.
        const Scalar req = std::cbrt(3 * in.volume[i] / (4 * 3.14159265358979323846));
        const Scalar c = cd * req * req * s;
        const Scalar aw = w.norm(), slope = std::max(aw, s * terminalVelocity(in.p, req));
        out.f[i] += c * aw * w;
        out.dfdv[i] -= c * slope * Mat3::Identity();
        if (aw > 0) out.dfdv[i] -= c * (w * w.transpose() / aw);
    }
}

} // namespace froth
