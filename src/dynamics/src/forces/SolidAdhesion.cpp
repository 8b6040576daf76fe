// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Solid adhesion (method.md §4.6): f = -sigma_sad W psi grad(psi) on every
// bubble that has ever touched a solid, while its ball meets one: the window
// W = solidWindow(psi, r) ends it where the ball leaves the wall, so that the
// well is as deep as the contact can make it, not a spring of unbounded
// reach.  Implicit in x (the window's derivative left out, as
// for the liquid adhesion).
#include "froth/Forces.h"

namespace froth {

void addSolidAdhesion(const ForceInput& in, ForceAccumulator& out)
{
    const Scalar ss = in.p.solidAdhesion;
    for (std::size_t i = 0; i < in.b.size(); ++i)
    {
        const Scalar psi = in.s.psi[i];
        const Scalar w = in.b.touchedSolid[i] ? solidWindow(psi, in.b.r[i]) : 0;
        if (!(w > 0)) continue;
        const Vec3& gp = in.s.gradPsi[i];
        out.f[i] -= ss * w * psi * gp;
        out.dfdx[i] -= ss * w * gp * gp.transpose();
    }
}

} // namespace froth
