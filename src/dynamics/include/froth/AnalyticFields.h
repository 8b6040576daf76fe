// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth dynamics — analytic liquids and solids for tests and verification.
#pragma once

#include <memory>
#include <vector>

#include "froth/Sampling.h"

namespace froth {

/// Liquid below the plane {up . x = level}: phi = up . x - level.
/// The flow is still, uniform (velocity U), or a solid-body vortex
/// u = omega × (x - centre).
class FlatLiquid : public LiquidField
{
public:
    enum class Flow { still, uniform, vortex };

    static FlatLiquid still(Scalar level, const Vec3& up = Vec3(0, 0, 1));
    static FlatLiquid uniform(Scalar level, const Vec3& U, const Vec3& up = Vec3(0, 0, 1));
    static FlatLiquid vortex(Scalar level, const Vec3& centre, const Vec3& omega,
                             const Vec3& up = Vec3(0, 0, 1));

    Vec3 velocity(const Vec3& x) const;
    Scalar phi(const Vec3& x) const { return up_.dot(x) - level_; }

    void sample(std::size_t n, const Vec3* x, Hint* hint,
                Scalar* phi, Vec3* gradPhi, Vec3* u) const override;
    void samplePhi(std::size_t n, const Vec3* p, const Hint* hint, Scalar* phi) const override;

    /// Number of points queried so far (tests check that unneeded fields
    /// are not sampled).
    mutable std::size_t centreQueries = 0, sphereQueries = 0, velocityQueries = 0;

private:
    FlatLiquid(Scalar level, const Vec3& up, Flow flow, const Vec3& a, const Vec3& b);
    Scalar level_;
    Vec3 up_;
    Flow flow_;
    Vec3 a_, b_; // uniform: U; vortex: centre, omega
};

/// An axis-aligned box [lo, hi] seen from inside: psi = distance to the
/// nearest wall (negative outside).  openTop leaves the face z = hi.z open
/// (a container).
class BoxContainer : public SolidField
{
public:
    BoxContainer(const Vec3& lo, const Vec3& hi, bool openTop = false);
    void psi(const Vec3& x, Scalar& psi, Vec3& grad) const;
    void sample(std::size_t n, const Vec3* x, Hint* hint, Scalar* psi, Vec3* gradPsi) const override;
    mutable std::size_t queries = 0;

private:
    Vec3 lo_, hi_;
    bool openTop_;
};

/// A solid ball: psi = |x - c| - R.
class SphereObstacle : public SolidField
{
public:
    SphereObstacle(const Vec3& centre, Scalar radius);
    void psi(const Vec3& x, Scalar& psi, Vec3& grad) const;
    void sample(std::size_t n, const Vec3* x, Hint* hint, Scalar* psi, Vec3* gradPsi) const override;

private:
    Vec3 c_;
    Scalar R_;
};

/// Union of solids: psi = min over the parts.
class SolidUnion : public SolidField
{
public:
    void add(std::shared_ptr<const SolidField> s) { parts_.push_back(std::move(s)); }
    void sample(std::size_t n, const Vec3* x, Hint* hint, Scalar* psi, Vec3* gradPsi) const override;

private:
    std::vector<std::shared_ptr<const SolidField>> parts_;
};

} // namespace froth
