// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Liquid adhesion (method.md §4.5): f = -sigma_lad phi grad(phi) on surface
// bubbles, weighted by the surface weight.  Implicit in x with
// ∂f/∂x ≈ -sigma_lad w grad(phi) grad(phi)ᵀ (the window's derivative is left
// out: it is small and would break symmetry of the linearisation).
#include "froth/Forces.h"

namespace froth {

void addLiquidAdhesion(const ForceInput& in, ForceAccumulator& out)
{
    const Scalar sl = in.p.liquidAdhesion;
    for (std::size_t i = 0; i < in.b.size(); ++i)
    {
        const Scalar w = in.s.surfaceWeight[i];
        if (w <= 0) continue;
        const Vec3& gp = in.s.gradPhi[i];
        out.f[i] -= sl * w * in.s.phi[i] * gp;
        out.dfdx[i] -= sl * w * gp * gp.transpose();
    }
}

} // namespace froth
