// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Strong interaction (method.md §4.1): a spring of rest length l_ij on every
// contact, implicit in x.  Jacobian after Choi & Ko 2002: the geometric term
// is dropped while the spring is compressed so that the system stays SPD.
//
// With drainage (wetness varying with height) the rest length uses the mean
// wetness of the pair, evaluated from phi sampled at the start of the step
// and held over it: the Jacobian below is then exact for the force being
// integrated.  The neglected coupling dl/dx = dl/dlambda dlambda/dphi grad(phi)
// is O(r / drainageHeight) of the spring term and would make the matrix
// unsymmetric (n grad(phi)^T).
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
    const double z = 2 * u - 1, t = 2 * 3.14159265358979323846 * w, s = std::sqrt(1 - z * z);
    return Vec3(s * std::cos(t), s * std::sin(t), z);
}
} // namespace

FROTH_CPU_CLONES void addStrongInteraction(const ForceInput& in, ForceAccumulator& out)
{
    const Bubbles& b = in.b;
    const Scalar k = in.p.stiffness;
    const Mat3 I = Mat3::Identity();
    const bool drainage = in.p.drainage() && in.s.phi.size() == b.size();
    std::vector<Scalar> lambda;
    if (drainage)
    {
        lambda.resize(b.size());
        for (std::size_t i = 0; i < b.size(); ++i) lambda[i] = in.p.wetnessAt(in.s.phi[i]);
    }
    for (std::size_t e = 0; e < in.topo.contacts.size(); ++e)
    {
        const auto [i, j] = in.topo.contacts[e];
        const Vec3 d = b.x[i] - b.x[j];
        Scalar len = d.norm();
        const Scalar l = restLength(b.r[i], b.r[j], drainage ? pairWetness(lambda[i], lambda[j]) : in.p.wetness);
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
