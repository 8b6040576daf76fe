// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Shared pieces of the force models and the dispatcher.
#include "froth/Forces.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace froth {

void ForceAccumulator::reset(std::size_t n, std::size_t contacts, std::size_t approaching)
{
    dfdvApproach.assign(approaching, 0.0);
    f.assign(n, Vec3::Zero());
    dfdx.assign(n, Mat3::Zero());
    dfdv.assign(n, Mat3::Zero());
    dfdxEdge.assign(contacts, Mat3::Zero());
    dfdvEdge.assign(contacts, 0.0);
    dfdvEdgeNormal.assign(contacts, 0.0);
}

Scalar submergedFraction(Scalar phi, Scalar r)
{
    if (!(phi < r)) return 0;   // also phi = +inf (no liquid) and NaN
    if (phi <= -r) return 1;
    const Scalar h = r - phi;   // depth of the cap below the surface
    return h * h * (3 * r - h) / (4 * r * r * r);
}

Scalar surfaceWindow(Scalar phi, Scalar r)
{
    const Scalar s = phi / r;
    if (!(std::abs(s) < 1)) return 0;
    return (1 - s * s) * (1 - s * s);
}

Scalar solidWindow(Scalar psi, Scalar r)
{
    if (!(psi > 0)) return psi <= 0 ? 1 : 0; // NaN: 0
    return surfaceWindow(psi, r);
}

Scalar gravitationalMass(const Parameters& p, Scalar V, Scalar s)
{
    return V * (p.rhoGas + p.filmMassFraction * p.rhoLiquid * (1 - s));
}

Scalar inertialMass(const Parameters& p, Scalar V, Scalar s)
{
    if (!(V > 0)) V = 0;
    return V * (p.rhoGas + p.rhoLiquid * (p.addedMass * s + p.filmMassFraction * (1 - s)));
}

Scalar terminalVelocity(const Parameters& p, Scalar r)
{
    const Scalar V = 4.0 / 3.0 * 3.14159265358979323846 * r * r * r, g = p.g.norm();
    const Scalar lift = ((p.buoyancy ? p.rhoLiquid * V : 0) - (p.gravity ? gravitationalMass(p, V, 1) : 0)) * g;
    if (!(lift > 0)) return 0;
    // c_drag r^2 v^2 + c_vis v = lift.
    const Scalar a = p.dragFactor() * r * r, b = p.viscousDamping;
    if (a > 0) return (-b + std::sqrt(b * b + 4 * a * lift)) / (2 * a);
    return b > 0 ? lift / b : std::numeric_limits<Scalar>::infinity();
}

void computeForces(const ForceInput& in, ForceAccumulator& out)
{
    const Parameters& p = in.p;
    out.reset(in.b.size(), in.topo.contacts.size(), in.topo.approaching.size());
    if (p.stiffness > 0) addStrongInteraction(in, out);
    if (p.weakAttraction > 0 && in.s.hasLiquid) addWeakInteraction(in, out);
    if (p.dragCoefficient > 0 && in.s.hasLiquid) addDrag(in, out);
    if (p.buoyancy && in.s.hasLiquid) addBuoyancy(in, out);
    if (p.liquidAdhesion > 0 && in.s.hasLiquid) addLiquidAdhesion(in, out);
    if (p.solidAdhesion > 0 && in.s.hasSolid) addSolidAdhesion(in, out);
    if (p.solidAttraction > 0 && in.s.hasSolid && in.s.hasLiquid) addSolidAttraction(in, out);
    if (p.gravity) addGravity(in, out);
    if (p.viscousDamping > 0 || p.laplacianDamping > 0 || p.filmDamping > 0) addDamping(in, out);
}

} // namespace froth
