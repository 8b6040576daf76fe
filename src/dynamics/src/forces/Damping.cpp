// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Damping (method.md §4.8): f = -c_vis v - c_lap L v, L the normalised graph
// Laplacian of the contact graph, (L v)_i = v_i - sum_j v_j / sqrt(|N_i||N_j|).
// Implicit in v (L is symmetric positive semi-definite).
//
// Film friction (Durian's bubble model, with the lubrication of the film
// between two spheres of reduced radius R* = r_i r_j / (r_i + r_j)): on
// every contact f_i = -(c_t (I - n nᵀ) + c_n n nᵀ)(v_i - v_j), squeezing
// the film costing c_n = filmDamping R*^2 (6 pi mu R*^2 / h), sliding along
// it c_t = filmDamping h R* (8/15) ln(R* / h) plus, once the film has an
// area A, its Couette shear filmDamping A / (6 pi), and its yield: a foam
// holds a shear stress tau_y = filmYield sigma / R (Princen and Kiss; R the
// pair's mean radius) before its films slide past each other, so a film
// resists sliding with up to tau_y A, regularised as a friction
// tau_y A / sqrt(|v_t|^2 + v_c^2) on the tangential velocity v_t with v_c
// a tenth of a radius per second (a film held below its yield creeps more
// slowly than what the scenes count as restless; the coefficient is taken
// at the step's start velocity, implicit in the step's).  It dissipates relative
// motion only, so a raft that moves as one feels none of it, and it cannot
// feed energy when a contact forms or ends; implicit, so an overdamped
// contact costs no stability.  Two bubbles that would touch within the step
// (Topology::approaching) are squeezed already (c_n, by their mean
// submerged fraction): the step that closes their gap drains their film.
//
// A bubble drains a film against the free surface and against a wall as
// well: each is a bubble of infinite radius (R* = r), and the friction acts
// on the velocity normal to it (relative to the liquid at the surface; the
// meniscus carries a bubble along the surface, so no tangential part):
// f = -filmDamping r^2 L ((v - u).n) n, n = grad(phi) or grad(psi), with L
// the lubrication of the gap, |phi| - r or psi - r, that the step's path
// closes to (ForceInput::lookahead): s h_film / gap, s the submerged
// fraction (a gap of air drains freely), up to s where the path reaches
// touch, on the way in only: at the free surface until the centre has
// reached it, and in the surface band by the surface weight (the exposed
// part of the cap drains; a bubble arriving under others pushes into the
// head freely); a floating bubble pushed further out drains no film (its
// meniscus moves with it).  At a wall the full film while a touching bubble
// presses further in, none while it leaves.
#include <algorithm>
#include <cmath>

#include "froth/Constants.h"
#include "froth/CpuClones.h"
#include "froth/Forces.h"

namespace froth {

namespace {
// The yield's regularisation speed, in radii per second.
constexpr Scalar yieldCreep = 0.1;
} // namespace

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
    const Scalar yield = in.p.filmYield * in.p.surfaceTension;
    if (cf > 0 || yield > 0)
    {
        // Lubrication of the film between two spheres: squeezing it (normal)
        // costs 6 pi mu R*^2 / h, sliding along it (tangential) only
        // 6 pi mu R* (8/15) ln(R* / h) (Goldman, Cox and Brenner), so that a
        // crowd of bubbles can flow past each other while no pair bounces.
        const Scalar hf = in.p.filmThickness;
        auto pairFrame = [&](std::int32_t i, std::int32_t j, Scalar& cn, Scalar& ct, Vec3& n) {
            const Scalar R = b.r[i] * b.r[j] / (b.r[i] + b.r[j]);
            cn = cf * R * R;
            ct = cf * hf * R * (8.0 / 15.0) * std::log(std::max<Scalar>(R / hf, 2.718281828459045));
            const Vec3 d = b.x[i] - b.x[j];
            const Scalar len = d.norm();
            n = len > 0 ? Vec3(d / len) : Vec3::UnitZ().eval();
        };
        // Once a film has formed, sliding shears it: a plane film of area A
        // and thickness h_film between surfaces that the surfactant makes
        // tangentially immobile is a Couette flow, mu A / h_film =
        // filmDamping A / (6 pi), over the gap around it as between spheres.
        const bool films = in.topo.hasFilms && in.topo.filmAreas.size() == in.topo.contacts.size();
        auto filmArea = [&](std::size_t e, std::int32_t i, std::int32_t j) -> Scalar {
            if (films) return in.topo.filmAreas[e];
            // The lens of the pair: the film of an isolated pair.
            const Scalar d = (b.x[i] - b.x[j]).norm(), ri = b.r[i], rj = b.r[j];
            const Scalar x = d > 0 ? (d * d + ri * ri - rj * rj) / (2 * d) : 0;
            return pi * std::max<Scalar>(0, ri * ri - x * x);
        };
        for (std::size_t e = 0; e < in.topo.contacts.size(); ++e)
        {
            const auto [i, j] = in.topo.contacts[e];
            Scalar cn, ct;
            Vec3 n;
            pairFrame(i, j, cn, ct, n);
            const Scalar area = filmArea(e, i, j);
            ct += cf * area / (6 * pi);
            const Vec3 dv = b.v[i] - b.v[j];
            if (yield > 0 && area > 0)
            {
                const Scalar Rm = 0.5 * (b.r[i] + b.r[j]), vc = yieldCreep * Rm;
                const Vec3 vt = dv - dv.dot(n) * n;
                ct += yield / Rm * area / std::sqrt(vt.squaredNorm() + vc * vc);
            }
            const Vec3 f = -ct * dv - (cn - ct) * dv.dot(n) * n;
            const Mat3 D = ct * I + (cn - ct) * n * n.transpose();
            out.f[i] += f;
            out.f[j] -= f;
            out.dfdv[i] -= D;
            out.dfdv[j] -= D;
            out.dfdvEdge[e] += ct;
            out.dfdvEdgeNormal[e] += cn - ct;
        }
        // Before they touch, the liquid between them is squeezed (a gap of
        // air drains freely): normal only, by their mean submerged fraction.
        for (std::size_t e = 0; e < in.topo.approaching.size(); ++e)
        {
            const auto [i, j] = in.topo.approaching[e];
            const Scalar s = in.s.submerged.size() == b.size() ? 0.5 * (in.s.submerged[i] + in.s.submerged[j]) : 0;
            if (!(s > 0)) continue;
            Scalar cn, ct;
            Vec3 n;
            pairFrame(i, j, cn, ct, n);
            // The impulse of the lubrication over the gap the step closes,
            // from g0 to g1: the integral of cn hf / g over the path is
            // cn hf ln(g0 / g1), which a constant coefficient over the step
            // carries when it is the path's mean (a coefficient of the film
            // at the path's end would tow the pair together from afar).
            const Vec3 dv = b.v[i] - b.v[j];
            const Scalar g0 = (b.x[i] - b.x[j]).norm() - b.r[i] - b.r[j];
            const Scalar ahead = std::max(in.lookaheads ? (*in.lookaheads)[i] : in.lookahead,
                                          in.lookaheads ? (*in.lookaheads)[j] : in.lookahead);
            const Scalar g1 = std::max(hf, g0 + ahead * std::min<Scalar>(0, dv.dot(n)));
            const Scalar mean = g0 > g1 * (1 + 1e-9) ? hf * std::log(g0 / g1) / (g0 - g1) : lubrication(g0, hf);
            const Scalar c = cn * s * mean;
            const Vec3 f = -c * dv.dot(n) * n;
            out.f[i] += f;
            out.f[j] -= f;
            out.dfdv[i] -= c * n * n.transpose();
            out.dfdv[j] -= c * n * n.transpose();
            out.dfdvApproach[e] += c;
        }
    }
    // Against the free surface and the walls: the lubrication of the gap the
    // step's path closes to (look-ahead), full once the ball meets them.
    auto ahead = [&](std::size_t i) { return in.lookaheads ? (*in.lookaheads)[i] : in.lookahead; };
    const Scalar hf = in.p.filmThickness;
    if (cf > 0 && in.s.hasLiquid)
        for (std::size_t i = 0; i < b.size(); ++i)
        {
            const Vec3& n = in.s.gradPhi[i];
            const Scalar phi = in.s.phi[i], r = b.r[i];
            if (!std::isfinite(phi) || !(n.squaredNorm() > 0)) continue;
            const Vec3 rel = in.s.hasVelocity ? Vec3(b.v[i] - in.s.u[i]) : b.v[i];
            const Scalar towards = phi < 0 ? rel.dot(n) : -rel.dot(n);
            // On the way in: the film above an arriving bubble drains until
            // its centre has reached the surface; a floating bubble pushed
            // further out drains nothing (its meniscus moves with it), so
            // that the foam rises freely as bubbles join it from below.
            // On the way in, until the centre has reached the surface: a
            // floating bubble pushed further out drains no film, its
            // meniscus moves with it (the drag of its submerged part damps
            // it), and the foam it belongs to rises freely as bubbles join
            // it from below.
            const Scalar gap = std::abs(phi) - r;
            const bool inBand = !(gap > hf);
            if (inBand && !(phi < 0 && towards > 0)) continue;
            // In the band only the exposed part of the cap drains against
            // the free surface (the surface weight): a bubble arriving under
            // others pushes into the head freely.
            const Scalar w = (inBand ? in.s.surfaceWeight[i] : in.s.submerged[i]) *
                             lubrication(gap - ahead(i) * std::max<Scalar>(0, towards), hf);
            if (w < 1e-3) continue;
            const Scalar c = cf * r * r * w;
            out.f[i] -= c * rel.dot(n) * n;
            out.dfdv[i] -= c * n * n.transpose();
        }
    if (cf > 0 && in.s.hasSolid)
        for (std::size_t i = 0; i < b.size(); ++i)
        {
            const Vec3& g = in.s.gradPsi[i];
            const Scalar psi = in.s.psi[i], r = b.r[i], gn = g.norm();
            if (!std::isfinite(psi) || !(gn > 0)) continue;
            const Vec3 n = g / gn;
            // On the way in: before touching by the lubrication of the gap,
            // once touching the full film while the bubble presses further
            // in (the film is squeezed), none while it leaves (a bubble
            // that nothing holds, a bead, leaves freely).
            const Scalar gap = psi - r, in_ = -b.v[i].dot(n);
            if (!(gap > hf) && !(in_ > 0)) continue;
            const Scalar w = gap > hf ? in.s.submerged[i] * lubrication(gap - ahead(i) * std::max<Scalar>(0, in_), hf) : 1;
            if (w < 1e-3) continue;
            const Scalar c = cf * r * r * w;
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
