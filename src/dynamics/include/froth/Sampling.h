// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth dynamics — how the core sees the liquid and the solids (method.md §8).
//
// Queries are batched: the core asks once per step for all bubbles, so an
// implementation on a mesh can walk from each bubble's hint (its cell) and
// interpolate without one virtual call per point.
#pragma once

#include <cstddef>

#include "froth/Types.h"

namespace froth {

/// The liquid: phi is the signed distance to the free surface, negative in
/// the liquid, |grad phi| = 1 near the surface; u the liquid velocity.
class LiquidField
{
public:
    virtual ~LiquidField() = default;

    /// phi, grad phi and (when u != nullptr) u at n points (bubble centres).
    /// hint[k] is the bubble's hint: a start guess that the implementation
    /// may update (the core stores it back in the bubble).
    virtual void sample(std::size_t n, const Vec3* x, Hint* hint,
                        Scalar* phi, Vec3* gradPhi, Vec3* u) const = 0;

    /// phi only, at n points on or near bubble spheres (classification
    /// samples); hint[k] is the owning bubble's hint, read only.
    virtual void samplePhi(std::size_t n, const Vec3* p, const Hint* hint,
                           Scalar* phi) const = 0;
};

/// The solids: psi is the signed distance to the solid, positive in the fluid.
class SolidField
{
public:
    virtual ~SolidField() = default;

    /// psi and grad psi at n points; hint as in LiquidField::sample.
    virtual void sample(std::size_t n, const Vec3* x, Hint* hint,
                        Scalar* psi, Vec3* gradPsi) const = 0;

    /// Whether the walls that contain the bubbles are the solids alone. A
    /// 2D slab's faces or a symmetry plane contain the bubbles (no centre
    /// crosses them) without being solids that bubbles stick to.
    virtual bool containerIsSolid() const { return true; }

    /// Signed distance to the container (positive inside) and its gradient,
    /// when containerIsSolid() is false.
    virtual void sampleContainer(std::size_t n, const Vec3* x, Hint* hint,
                                 Scalar* dist, Vec3* grad) const
    {
        sample(n, x, hint, dist, grad);
    }
};

/// Which fields a configured foam needs, so that a caller computes and
/// samples only those.
struct FieldNeeds
{
    bool liquid = false;         ///< phi and grad phi at the centres
    bool liquidVelocity = false; ///< u at the centres (drag)
    bool sphereSamples = false;  ///< phi on bubble spheres (classification)
    bool solid = false;          ///< psi and grad psi (walls, solid forces)
};

} // namespace froth
