// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Strong interaction (method.md §4.1): a spring of rest length l_ij on every
// contact, implicit in x.  A film transmits the force between two bubbles
// (the Laplace pressure across its area), so the spring is scaled by the
// film's area over that of the isolated pair at rest (filmShare, at most 1):
// it grows from zero as a film forms where two balls first touch and fades
// as a third bubble covers it, instead of switching on and off at full force
// with the alpha complex (method.md, "Energy").  The share is held over the
// step (the Jacobian's factor too).  Jacobian after Choi & Ko 2002: the geometric term
// is dropped while the spring is compressed so that the system stays SPD.
//
// With drainage (wetness varying with height) the rest length uses the mean
// wetness of the pair, evaluated from phi sampled at the start of the step
// and held over it: the Jacobian below is then exact for the force being
// integrated.  The neglected coupling dl/dx = dl/dlambda dlambda/dphi grad(phi)
// is O(r / drainageHeight) of the spring term and would make the matrix
// unsymmetric (n grad(phi)^T).
#include <algorithm>

#include "froth/CpuClones.h"
#include "froth/Forces.h"

namespace froth {

namespace {
// Direction for coincident centres: deterministic in the two ids so that
// duplicates separate the same way in every run.
Vec3 fallbackDirection(BubbleId a, BubbleId b)
{
    std::uint64_t h = a * 0x9E3779B97F4A7C15ull ^ (b + 0x632BE59BD9B4E019ull);
    h ^= h >> 31; h *= 0xBF58476D1CE4E5B9ull; h ^= h >> 29;
    const double u = (h & 0xFFFFFF) / double(0x1000000), w = ((h >> 24) & 0xFFFFFF) / double(0x1000000);
    const double z = 2 * u - 1, t = 2 * pi * w, s = std::sqrt(1 - z * z);
    return Vec3(s * std::cos(t), s * std::sin(t), z);
}
} // namespace

Scalar filmShare(Scalar area, Scalar ri, Scalar rj, Scalar l)
{
    // Lens of two balls at distance l: plane at a from x_i, radius^2 ri^2 - a^2.
    const Scalar a = (l * l + ri * ri - rj * rj) / (2 * l), rho2 = ri * ri - a * a;
    const Scalar rest = pi * std::max(rho2, 0.01 * std::min(ri, rj) * std::min(ri, rj));
    // Full force from a quarter of the isolated pair's film on: a film that
    // a dense foam's neighbours cut down still carries the whole spring (a
    // share that kept falling with the cut let a deep pile squeeze itself
    // into hidden bubbles), and a forming film ramps it from zero.
    return std::clamp(4 * area / rest, Scalar(0), Scalar(1));
}

FROTH_CPU_CLONES void addStrongInteraction(const ForceInput& in, ForceAccumulator& out)
{
    const Bubbles& b = in.b;
    const Scalar kAll = in.p.stiffness;
    const Mat3 I = Mat3::Identity();
    const bool drainage = in.p.drainage() && in.s.phi.size() == b.size();
    std::vector<Scalar> lambda;
    if (drainage)
    {
        lambda.resize(b.size());
        for (std::size_t i = 0; i < b.size(); ++i) lambda[i] = in.p.wetnessAt(in.s.phi[i]);
    }
    // The film carries the force: by its area over that of an isolated pair
    // at rest, when the film areas are known (not for a hidden bubble's
    // contacts, which have none and must push it out).
    const bool films = in.topo.hasFilms && in.topo.filmAreas.size() == in.topo.contacts.size();
    std::vector<std::uint8_t> hidden;
    if (films)
    {
        hidden.assign(b.size(), 0);
        for (auto h : in.topo.hidden) hidden[h] = 1;
    }
    for (std::size_t e = 0; e < in.topo.contacts.size(); ++e)
    {
        const auto [i, j] = in.topo.contacts[e];
        const Vec3 d = b.x[i] - b.x[j];
        Scalar len = d.norm();
        const Scalar l = restLength(b.r[i], b.r[j], drainage ? pairWetness(lambda[i], lambda[j]) : in.p.wetness);
        const Scalar k = films && !hidden[i] && !hidden[j] ? kAll * filmShare(in.topo.filmAreas[e], b.r[i], b.r[j], l) : kAll;
        if (!(k > 0)) continue;
        Vec3 n;
        if (len > 1e-12 * l) n = d / len;
        else { n = fallbackDirection(b.id[i], b.id[j]); len = 0; }
        const Vec3 fi = -k * (len - l) * n;
        out.f[i] += fi;
        out.f[j] -= fi;
        const Mat3 nn = n * n.transpose();
        Mat3 K = -k * nn;
        if (len > l) K -= k * (1.0 - l / len) * (I - nn);
        out.dfdx[i] += K;
        out.dfdx[j] += K;
        out.dfdxEdge[e] -= K;
    }
}

} // namespace froth
