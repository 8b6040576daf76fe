// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Damping (method.md §4.8): f = -c_vis v - c_lap L v, L the normalised graph
// Laplacian of the contact graph, (L v)_i = v_i - sum_j v_j / sqrt(|N_i||N_j|).
// Implicit in v (L is symmetric positive semi-definite).
//
// Film friction (Durian's bubble model): on every contact
// f_i = -b_ij (v_i - v_j), b_ij = filmDamping R*^2.  It dissipates relative
// motion only, so a raft that moves as one feels none of it, and it cannot
// feed energy when a contact forms or ends; implicit, so an overdamped
// contact costs no stability.
//
// A surface bubble drains a film against the free surface as well: the
// surface is a bubble of infinite radius (R* = r), and the friction acts on
// the velocity normal to it relative to the liquid,
// f = -filmDamping r^2 W ((v - u).n) n, n = grad(phi), W the surface weight
// (the meniscus carries the bubble along the surface: no tangential part).
// It acts from the step in which the bubble's path enters the surface band
// (ForceInput::lookahead).
// A bubble whose ball meets a solid (psi < r) drains its film on the wall
// the same way, faded in by the surface window W(psi / r).
#include <algorithm>
#include <cmath>

#include "froth/CpuClones.h"
#include "froth/Forces.h"

namespace froth {

FROTH_CPU_CLONES void addDamping(const ForceInput& in, ForceAccumulator& out)
{
    const Bubbles& b = in.b;
    const Scalar cv = in.p.viscousDamping, cl = in.p.laplacianDamping, cf = in.p.filmDamping;
    const Mat3 I = Mat3::Identity();
    if (cv > 0)
        for (std::size_t i = 0; i < b.size(); ++i)
        {
            out.f[i] -= cv * b.v[i];
            out.dfdv[i] -= cv * I;
        }
    if (cf > 0)
        for (std::size_t e = 0; e < in.topo.contacts.size(); ++e)
        {
            const auto [i, j] = in.topo.contacts[e];
            const Scalar R = b.r[i] * b.r[j] / (b.r[i] + b.r[j]), c = cf * R * R;
            const Vec3 f = -c * (b.v[i] - b.v[j]);
            out.f[i] += f;
            out.f[j] -= f;
            out.dfdv[i] -= c * I;
            out.dfdv[j] -= c * I;
            out.dfdvEdge[e] += c;
        }
    if (cf > 0 && in.s.hasLiquid)
        for (std::size_t i = 0; i < b.size(); ++i)
        {
            const Vec3& n = in.s.gradPhi[i];
            const Vec3 rel = in.s.hasVelocity ? Vec3(b.v[i] - in.s.u[i]) : b.v[i];
            Scalar w = in.s.surfaceWeight[i];
            const Scalar phi = in.s.phi[i], ahead = phi + in.lookahead * rel.dot(n);
            if (std::isfinite(ahead) && std::min(phi, ahead) < b.r[i] && std::max(phi, ahead) > -b.r[i])
                w = std::max(w, surfaceWindow(std::clamp<Scalar>(0, std::min(phi, ahead), std::max(phi, ahead)), b.r[i]));
            if (!(w > 0)) continue;
            const Scalar c = cf * b.r[i] * b.r[i] * w;
            out.f[i] -= c * rel.dot(n) * n;
            out.dfdv[i] -= c * n * n.transpose();
        }
    if (cf > 0 && in.s.hasSolid)
        for (std::size_t i = 0; i < b.size(); ++i)
        {
            const Scalar psi = in.s.psi[i], r = b.r[i];
            const Scalar wall = psi > 0 ? surfaceWindow(psi, r) : psi <= 0 ? 1 : 0;
            if (!(wall > 0)) continue;
            const Vec3& g = in.s.gradPsi[i];
            const Scalar gn = g.norm();
            if (!(gn > 0)) continue;
            const Vec3 n = g / gn;
            const Scalar c = cf * r * r * wall;
            out.f[i] -= c * b.v[i].dot(n) * n;
            out.dfdv[i] -= c * n * n.transpose();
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
