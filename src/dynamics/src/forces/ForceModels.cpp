// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Shared pieces of the force models and the dispatcher (the table of
// froth/ForceTable.h, in its order).
#include "froth/Forces.h"
#include "froth/ForceTable.h"

#include <algorithm>
#include <cmath>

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

void computeForces(const ForceInput& in, ForceAccumulator& out)
{
    out.reset(in.b.size(), in.topo.contacts.size(), in.topo.approaching.size());
    for (const ForceModel& m : forceModels())
        if (m.applies(in.p, in.s)) m.add(in, out);
}

} // namespace froth
