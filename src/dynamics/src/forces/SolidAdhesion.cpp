// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Solid adhesion (method.md §4.6): f = -sigma_sad psi grad(psi) on every
// bubble that has ever touched a solid.  Implicit in x.
#include "froth/Forces.h"

namespace froth {

void addSolidAdhesion(const ForceInput& in, ForceAccumulator& out)
{
    const Scalar ss = in.p.solidAdhesion;
    for (std::size_t i = 0; i < in.b.size(); ++i)
    {
        if (!in.b.touchedSolid[i] || !std::isfinite(in.s.psi[i])) continue;
        const Vec3& gp = in.s.gradPsi[i];
        out.f[i] -= ss * in.s.psi[i] * gp;
        out.dfdx[i] -= ss * gp * gp.transpose();
    }
}

} // namespace froth
