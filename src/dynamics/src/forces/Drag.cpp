// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Drag (method.md §4.3): f = c_drag r^2 |u - v| (u - v), c_drag = pi/2 C_D rho_l,
// faded by the submerged fraction.  Implicit in v:
// ∂f/∂v = -c (|w| I + w wᵀ/|w|), w = u - v.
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
        const Scalar c = cd * b.r[i] * b.r[i] * s;
        const Scalar aw = w.norm();
        out.f[i] += c * aw * w;
        if (aw > 0) out.dfdv[i] -= c * (aw * Mat3::Identity() + w * w.transpose() / aw);
    }
}

} // namespace froth
