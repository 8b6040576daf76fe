// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Drag (method.md §4.3): f = a(|w|) w, w = u - v, a = pi/8 C_D rho_l d^2 |w|
// under the configured law (froth/DragLaws.h; c_drag r^2 |w| for a constant
// C_D, c_drag = pi/2 C_D rho_l), d the volume-equivalent diameter of V0,
// faded by the submerged fraction.  Implicit in v:
// ∂f/∂v = -a (I + q ŵ ŵᵀ), q = d ln a / d ln |w|, with a in the first term
// taken at no less than the bubble's terminal velocity v_t.  Linearised at
// a bubble at rest the quadratic drag has no slope, and one step would
// accelerate it far past v_t (a step of 1/30 s to twice v_t at 0.4 mm); the
// steeper slope only damps the approach, since the force itself is exact,
// so the steady state is the same.
#include <algorithm>
#include <cmath>
#include <limits>

#include "froth/BallGeometry.h" // pi
#include "froth/DragLaws.h"
#include "froth/Forces.h"

namespace froth {

void addDrag(const ForceInput& in, ForceAccumulator& out)
{
    const Bubbles& b = in.b;
    const Parameters& p = in.p;
    for (std::size_t i = 0; i < b.size(); ++i)
    {
        const Scalar s = in.s.submerged[i];
        if (s <= 0) continue;
        const Vec3 w = (in.s.hasVelocity ? in.s.u[i] : Vec3::Zero().eval()) - b.v[i];
        // The bubble's own size: the volume-equivalent radius, not the
        // power weight, which the volume correction moves off it in a cluster.
        const Scalar req = std::cbrt(3 * in.volume[i] / (4 * pi));
        const Scalar aw = w.norm();
        if (p.dragLaw == DragLaw::constant)
        {
            const Scalar c = p.dragFactor() * req * req * s, slope = std::max(aw, s * terminalVelocity(p, req));
            out.f[i] += c * aw * w;
            out.dfdv[i] -= c * slope * Mat3::Identity();
            if (aw > 0) out.dfdv[i] -= c * (w * w.transpose() / aw);
            continue;
        }
        const DragRate d = dragRate(p, req, aw);
        // a grows with the speed, so a(max(|w|, s v_t)) = max(a(|w|), a(s v_t));
        // and |w| >= s v_t exactly where the drag and damping at |w| / s
        // reach the lift: v_t (a root) only for a bubble slower than that.
        Scalar slope = d.rate;
        const Scalar lift = terminalDrag(p, req);
        if (lift > 0)
        {
            bool slower = true;
            if (aw > 0)
            {
                const Scalar full = aw / s;
                slower = (dragRate(p, req, full).rate + p.viscousDamping) * full < lift;
            }
            if (slower) slope = dragRate(p, req, s * terminalVelocity(p, req)).rate;
        }
        out.f[i] += s * d.rate * w;
        out.dfdv[i] -= s * slope * Mat3::Identity();
        if (aw > 0) out.dfdv[i] -= s * d.rate * d.slope * (w * w.transpose() / (aw * aw));
    }
}

Scalar terminalDrag(const Parameters& p, Scalar r)
{
    const Scalar V = 4.0 / 3.0 * pi * r * r * r, g = p.g.norm();
    return ((p.buoyancy ? p.rhoLiquid * V : 0) - (p.gravity ? gravitationalMass(p, V, 1) : 0)) * g;
}

Scalar terminalVelocity(const Parameters& p, Scalar r)
{
    const Scalar lift = terminalDrag(p, r), b = p.viscousDamping;
    if (!(lift > 0)) return 0;
    if (!(p.dragCoefficient > 0)) return b > 0 ? lift / b : std::numeric_limits<Scalar>::infinity();
    if (p.dragLaw == DragLaw::constant)
    {
        // c_drag r^2 v^2 + c_vis v = lift.
        const Scalar a = p.dragFactor() * r * r;
        return (-b + std::sqrt(b * b + 4 * a * lift)) / (2 * a);
    }
    return lawTerminalVelocity(p, r, lift, b);
}

} // namespace froth
