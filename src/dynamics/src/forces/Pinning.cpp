// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Contact-line pinning on solids (doc/parameters.md "Pinning"): a bubble
// whose ball meets a solid has a contact line there, and contact-angle
// hysteresis holds it against sliding with up to
//     F_pin = k sigma w (cos theta_r - cos theta_a)
// (Furmidge; k = 24/pi^3 for a circular contact, Extrand & Gent), w the
// width of the contact, here the chord 2 sqrt(r^2 - psi^2) where the ball
// meets the wall (2 r with the centre on it), so that F_pin fades to zero
// as the ball leaves.  Coulomb friction in the wall's plane, as the
// static and kinetic hysteresis force of a drop on an incline:
//   - sticking (slower than the creep speed v_s, or a bubble that a
//     sliding step would bring to rest): f = -(F_pin / v_s) v_t, implicit,
//     so that a bubble pushed by less than F_pin creeps at under v_s and
//     one pushed harder leaves the stick within a step;
//   - sliding: f = -F_pin v_t / |v_t|, its change of direction implicit
//     (∂f/∂v = -F_pin / |v_t| (T - t tᵀ), T the tangential projector).
// It reads the sum of all the other forces (their explicit part): it runs
// last (froth/ForceTable.h).  The wall is at rest.
#include <cmath>

#include "froth/Forces.h"

namespace froth {

Scalar pinningForce(const Parameters& p, Scalar r, Scalar psi)
{
    if (!(psi < r) || !(p.pinningHysteresis > 0)) return 0; // also psi = +inf (no solid), NaN
    const Scalar q = psi > 0 ? psi : 0;
    return p.pinningFactor * p.surfaceTension * 2 * std::sqrt(r * r - q * q) * p.pinningHysteresis;
}

void addPinning(const ForceInput& in, ForceAccumulator& out)
{
    const Bubbles& b = in.b;
    const Parameters& p = in.p;
    const Scalar vs = p.pinningCreep;
    for (std::size_t i = 0; i < b.size(); ++i)
    {
        const Scalar F = pinningForce(p, b.r[i], in.s.psi[i]);
        if (!(F > 0)) continue;
        const Scalar gn = in.s.gradPsi[i].norm();
        if (!(gn > 0) || !std::isfinite(gn)) continue;
        const Vec3 n = in.s.gradPsi[i] / gn;
        const Mat3 T = Mat3::Identity() - n * n.transpose();
        const Vec3 vt = T * b.v[i];
        const Scalar speed = vt.norm();
        bool stick = !(speed > vs);
        if (!stick)
        {
            // A sliding step that would stop it: it sticks within the step.
            const Scalar h = in.lookaheads ? (*in.lookaheads)[i] : in.lookahead;
            const Scalar m = inertialMass(p, in.volume[i], in.s.submerged.empty() ? 0 : in.s.submerged[i]);
            const Vec3 t = vt / speed;
            stick = h > 0 && m > 0 && speed + h * (out.f[i].dot(t) - F) / m <= 0;
        }
        if (stick)
        {
            const Scalar c = F / vs;
            out.f[i] -= c * vt;
            out.dfdv[i] -= c * T;
        }
        else
        {
            const Vec3 t = vt / speed;
            out.f[i] -= F * t;
            out.dfdv[i] -= (F / speed) * (T - t * t.transpose());
        }
    }
}

} // namespace froth
