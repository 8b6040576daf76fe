// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
#include "froth/AnalyticFields.h"

#include <algorithm>
#include <cmath>

namespace froth {

FlatLiquid::FlatLiquid(Scalar level, const Vec3& up, Flow flow, const Vec3& a, const Vec3& b)
    : level_(level), up_(up.normalized()), flow_(flow), a_(a), b_(b)
{
    if (!std::isfinite(level)) throw InvalidInput("FlatLiquid: level must be finite");
    if (!(up.norm() > 0) || !up.allFinite()) throw InvalidInput("FlatLiquid: up must be a non-zero finite vector");
}

FlatLiquid FlatLiquid::still(Scalar level, const Vec3& up)
{
    return FlatLiquid(level, up, Flow::still, Vec3::Zero(), Vec3::Zero());
}

FlatLiquid FlatLiquid::uniform(Scalar level, const Vec3& U, const Vec3& up)
{
    return FlatLiquid(level, up, Flow::uniform, U, Vec3::Zero());
}

FlatLiquid FlatLiquid::vortex(Scalar level, const Vec3& centre, const Vec3& omega, const Vec3& up)
{
    return FlatLiquid(level, up, Flow::vortex, centre, omega);
}

Vec3 FlatLiquid::velocity(const Vec3& x) const
{
    switch (flow_)
    {
    case Flow::still: return Vec3::Zero();
    case Flow::uniform: return a_;
    case Flow::vortex: return b_.cross(x - a_);
    }
    return Vec3::Zero();
}

void FlatLiquid::sample(std::size_t n, const Vec3* x, Hint*, Scalar* phi, Vec3* gradPhi, Vec3* u) const
{
    centreQueries += n;
    for (std::size_t k = 0; k < n; ++k)
    {
        phi[k] = up_.dot(x[k]) - level_;
        gradPhi[k] = up_;
    }
    if (u)
    {
        velocityQueries += n;
        for (std::size_t k = 0; k < n; ++k) u[k] = velocity(x[k]);
    }
}

void FlatLiquid::samplePhi(std::size_t n, const Vec3* p, const Hint*, Scalar* phi) const
{
    sphereQueries += n;
    for (std::size_t k = 0; k < n; ++k) phi[k] = up_.dot(p[k]) - level_;
}

BoxContainer::BoxContainer(const Vec3& lo, const Vec3& hi, bool openTop) : lo_(lo), hi_(hi), openTop_(openTop)
{
    if (!lo.allFinite() || !hi.allFinite() || !((hi - lo).minCoeff() > 0))
        throw InvalidInput("BoxContainer: hi must exceed lo in every coordinate");
}

void BoxContainer::psi(const Vec3& x, Scalar& psi, Vec3& grad) const
{
    // Inside: distance to the nearest wall.  Outside: minus the distance to
    // the box (exact), so that projection along grad lands on the wall.
    Vec3 outside = Vec3::Zero();
    for (int a = 0; a < 3; ++a)
    {
        if (x[a] < lo_[a]) outside[a] = x[a] - lo_[a];
        else if (x[a] > hi_[a] && !(openTop_ && a == 2)) outside[a] = x[a] - hi_[a];
    }
    const Scalar od = outside.norm();
    if (od > 0)
    {
        psi = -od;
        grad = -outside / od;
        return;
    }
    psi = std::numeric_limits<Scalar>::infinity();
    grad = Vec3::Zero();
    for (int a = 0; a < 3; ++a)
    {
        const Scalar dl = x[a] - lo_[a];
        if (dl < psi) { psi = dl; grad = Vec3::Unit(a); }
        if (openTop_ && a == 2) continue;
        const Scalar dh = hi_[a] - x[a];
        if (dh < psi) { psi = dh; grad = -Vec3::Unit(a); }
    }
}

void BoxContainer::sample(std::size_t n, const Vec3* x, Hint*, Scalar* psiOut, Vec3* gradOut) const
{
    queries += n;
    for (std::size_t k = 0; k < n; ++k) psi(x[k], psiOut[k], gradOut[k]);
}

SphereObstacle::SphereObstacle(const Vec3& centre, Scalar radius) : c_(centre), R_(radius)
{
    if (!centre.allFinite()) throw InvalidInput("SphereObstacle: centre must be finite");
    if (!(radius > 0) || !std::isfinite(radius)) throw InvalidInput("SphereObstacle: radius must be positive and finite");
}

void SphereObstacle::psi(const Vec3& x, Scalar& psi, Vec3& grad) const
{
    const Vec3 d = x - c_;
    const Scalar l = d.norm();
    psi = l - R_;
    grad = l > 0 ? Vec3(d / l) : Vec3::UnitZ();
}

void SphereObstacle::sample(std::size_t n, const Vec3* x, Hint*, Scalar* psiOut, Vec3* gradOut) const
{
    for (std::size_t k = 0; k < n; ++k) psi(x[k], psiOut[k], gradOut[k]);
}

void SolidUnion::sample(std::size_t n, const Vec3* x, Hint* hint, Scalar* psi, Vec3* gradPsi) const
{
    std::fill(psi, psi + n, std::numeric_limits<Scalar>::infinity());
    std::fill(gradPsi, gradPsi + n, Vec3::Zero());
    std::vector<Scalar> p(n);
    std::vector<Vec3> g(n);
    for (const auto& s : parts_)
    {
        s->sample(n, x, hint, p.data(), g.data());
        for (std::size_t k = 0; k < n; ++k)
            if (p[k] < psi[k]) { psi[k] = p[k]; gradPsi[k] = g[k]; }
    }
}

} // namespace froth
