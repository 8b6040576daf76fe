// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Damping (method.md §4.8): f = -c_vis v - c_lap L v, L the normalised graph
// Laplacian of the contact graph, (L v)_i = v_i - sum_j v_j / sqrt(|N_i||N_j|).
// Implicit in v (L is symmetric positive semi-definite).
#include "froth/CpuClones.h"
#include "froth/Forces.h"

namespace froth {

FROTH_CPU_CLONES void addDamping(const ForceInput& in, ForceAccumulator& out)
{
    const Bubbles& b = in.b;
    const Scalar cv = in.p.viscousDamping, cl = in.p.laplacianDamping;
    const Mat3 I = Mat3::Identity();
    if (cv > 0)
        for (std::size_t i = 0; i < b.size(); ++i)
        {
            out.f[i] -= cv * b.v[i];
            out.dfdv[i] -= cv * I;
        }
    if (cl > 0 && !in.topo.contacts.empty())
    {
        std::vector<std::int32_t> deg(b.size(), 0);
        for (const auto& [i, j] : in.topo.contacts) { ++deg[i]; ++deg[j]; }
        for (std::size_t i = 0; i < b.size(); ++i)
            if (deg[i] > 0)
            {
                out.f[i] -= cl * b.v[i];
                out.dfdv[i] -= cl * I;
            }
        for (std::size_t e = 0; e < in.topo.contacts.size(); ++e)
        {
            const auto [i, j] = in.topo.contacts[e];
            const Scalar c = cl / std::sqrt(Scalar(deg[i]) * deg[j]);
            out.f[i] += c * b.v[j];
            out.f[j] += c * b.v[i];
            out.dfdvEdge[e] += c;
        }
    }
}

} // namespace froth
