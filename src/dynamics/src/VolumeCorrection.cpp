// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
#include "froth/VolumeCorrection.h"

#include <algorithm>
#include <cmath>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

namespace froth {

VolumeError volumeError(const Bubbles& b, const Topology& t, const std::vector<Scalar>& factor)
{
    if (!t.hasVolumes) return VolumeError();
    return volumeError(b, t.volumes, factor);
}

VolumeError volumeError(const Bubbles& b, const std::vector<Scalar>& V, const std::vector<Scalar>& factor)
{
    VolumeError e;
    if (b.empty() || V.size() != b.size()) return e;
    for (std::size_t i = 0; i < b.size(); ++i)
    {
        const Scalar err = std::abs(factor[i] * V[i] - b.V0[i]) / b.V0[i];
        e.max = std::max(e.max, err);
        e.mean += err;
    }
    e.mean /= b.size();
    return e;
}

std::vector<Scalar> movedVolumes(const Bubbles& b, const Topology& t, const std::vector<Vec3>& x0)
{
    std::vector<Scalar> V(t.volumes);
    if (!t.hasFilms) return V;
    for (std::size_t e = 0; e < t.contacts.size(); ++e)
    {
        const Scalar A = t.filmAreas[e];
        if (!(A > 0)) continue;
        const auto [i, j] = t.contacts[e];
        const Vec3 u = x0[j] - x0[i];
        const Scalar d = u.norm();
        if (!(d > 0)) continue;
        // The plane of (i, j) lies at a_ij = (d^2 + w_i - w_j) / (2 d) from x_i.
        const Scalar dd = (u / d).dot((b.x[j] - b.x[i]) - u), q = (b.r[i] * b.r[i] - b.r[j] * b.r[j]) / (2 * d * d);
        V[i] += A * (0.5 - q) * dd;
        V[j] += A * (0.5 + q) * dd;
    }
    for (auto& v : V) v = std::max<Scalar>(v, 0);
    return V;
}

VolumeJacobian volumeJacobian(const std::vector<Scalar>& r, const Topology& t, const std::vector<Vec3>& x)
{
    const std::size_t n = r.size();
    VolumeJacobian J;
    J.edge.assign(t.contacts.size(), 0.0);
    J.diag.assign(n, 0.0);
    std::vector<Scalar> planeSum(n, 0.0);
    for (std::size_t e = 0; e < t.contacts.size(); ++e)
    {
        const Scalar A = t.filmAreas[e];
        if (!(A > 0)) continue;
        const auto [i, j] = t.contacts[e];
        const Scalar d = (x[i] - x[j]).norm();
        if (!(d > 0)) continue;
        const Scalar c = A / (2 * d), wi = r[i] * r[i], wj = r[j] * r[j];
        J.edge[e] = c;
        J.diag[i] += c;
        J.diag[j] += c;
        planeSum[i] += (d * d + wi - wj) / (2 * d) * A;
        planeSum[j] += (d * d + wj - wi) / (2 * d) * A;
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        const Scalar sphere = 4 * pi * r[i] * r[i];
        // Free sphere area, within round-off of [0, 4 pi r^2].
        const Scalar S = std::clamp((3 * t.volumes[i] - planeSum[i]) / r[i], 0.0, sphere);
        // A floor keeps J definite for a bubble whose films and free area
        // vanish together (nearly hidden): 1e-6 of an isolated bubble's.
        J.diag[i] += std::max(S / (2 * r[i]), 1e-6 * sphere / (2 * r[i]));
    }
    return J;
}

void carryVolumes(const Bubbles& b, const std::vector<Scalar>& rBefore, const VolumeJacobian& J, Topology& t)
{
    std::vector<Scalar> dw(b.size());
    for (std::size_t i = 0; i < b.size(); ++i) dw[i] = b.r[i] * b.r[i] - rBefore[i] * rBefore[i];
    std::vector<Scalar> dV(b.size());
    for (std::size_t i = 0; i < b.size(); ++i) dV[i] = J.diag[i] * dw[i];
    for (std::size_t e = 0; e < t.contacts.size(); ++e)
    {
        const auto [i, j] = t.contacts[e];
        dV[i] -= J.edge[e] * dw[j];
        dV[j] -= J.edge[e] * dw[i];
    }
    for (std::size_t i = 0; i < b.size(); ++i) t.volumes[i] = std::max<Scalar>(0, t.volumes[i] + dV[i]);
}

int correctVolumesNewton(Bubbles& b, const Topology& t, const std::vector<Vec3>& x, const std::vector<Scalar>& V,
                         const std::vector<Scalar>& factor, Scalar gammaH, Scalar damping)
{
    if (b.empty() || !(gammaH > 0)) return 0;
    return correctVolumesNewton(b, t, volumeJacobian(b.r, t, x), V, factor, gammaH, damping);
}

int correctVolumesNewton(Bubbles& b, const Topology& t, const VolumeJacobian& jac, const std::vector<Scalar>& V,
                         const std::vector<Scalar>& factor, Scalar gammaH, Scalar damping)
{
    const std::size_t n = b.size();
    const Scalar gh = std::min<Scalar>(1, std::max<Scalar>(0, gammaH));
    if (!n || gh == 0) return 0;
    std::vector<Eigen::Triplet<Scalar>> entries;
    entries.reserve(2 * t.contacts.size() + n);
    for (std::size_t e = 0; e < t.contacts.size(); ++e)
    {
        if (!(jac.edge[e] > 0)) continue;
        const auto [i, j] = t.contacts[e];
        entries.emplace_back(i, j, -jac.edge[e]);
        entries.emplace_back(j, i, -jac.edge[e]);
    }
    Eigen::VectorXd rhs(n);
    std::vector<std::uint8_t> hidden(n, 0);
    for (auto h : t.hidden) hidden[h] = 1;
    for (std::size_t i = 0; i < n; ++i)
    {
        rhs[i] = hidden[i] ? 0.0 : (1 + damping) * gh * (b.V0[i] / factor[i] - V[i]);
        entries.emplace_back(i, i, (1 + damping) * jac.diag[i]);
    }
    Eigen::SparseMatrix<Scalar> J(n, n);
    J.setFromTriplets(entries.begin(), entries.end());
    Eigen::ConjugateGradient<Eigen::SparseMatrix<Scalar>, Eigen::Lower | Eigen::Upper> cg;
    // Converged to round-off: the step must not depend on where CG stops
    // (a restart, or a replica, sees the volumes to round-off only).
    cg.setTolerance(1e-13);
    cg.setMaxIterations(2000);
    cg.compute(J);
    const Eigen::VectorXd dw = cg.solve(rhs);
    const Scalar lo = 1 / maxVolumeRatioRoot, hi = maxVolumeRatioRoot;
    for (std::size_t i = 0; i < n; ++i)
    {
        const Scalar r = b.r[i], req = std::cbrt(3 * b.V0[i] / (4 * pi));
        Scalar q = hi; // hidden: grow by the bound until it shows
        if (!hidden[i])
        {
            const Scalar w = r * r + (std::isfinite(dw[i]) ? dw[i] : 0.0);
            q = w > 0 ? std::clamp(std::sqrt(w) / r, lo, hi) : lo;
        }
        b.r[i] = std::clamp(r * q, 0.5 * req, maxRadiusFactor * req);
    }
    return int(cg.iterations());
}

void correctVolumes(Bubbles& b, const std::vector<Scalar>& volumes, const std::vector<Scalar>& factor, Scalar gammaH)
{
    const Scalar gh = std::min<Scalar>(1, std::max<Scalar>(0, gammaH));
    const Scalar lo = 1 / maxVolumeRatioRoot, hi = maxVolumeRatioRoot;
    for (std::size_t i = 0; i < b.size(); ++i)
    {
        const Scalar V = factor[i] * volumes[i];
        // V = 0 (hidden): grow by the bound, never divide by zero.
        const Scalar q = V > 0 ? std::clamp(std::cbrt(b.V0[i] / V), lo, hi) : hi;
        // The ball stays within [0.5, 2.5] of the volume-equivalent radius:
        // a hidden bubble grows until it shows, not without bound.
        const Scalar req = std::cbrt(3 * b.V0[i] / (4 * pi));
        b.r[i] = std::clamp(b.r[i] * (1 + gh * (q - 1)), 0.5 * req, maxRadiusFactor * req);
    }
}

} // namespace froth
