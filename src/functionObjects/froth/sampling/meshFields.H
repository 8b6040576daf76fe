/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
Class
    Foam::frothSampling::meshLiquid
    Foam::frothSampling::meshSolid

Description
    The foam core's LiquidField and SolidField on an OpenFOAM mesh, through a
    meshSampler.

    Parallel: every processor holds the whole foam and steps it identically
    (the foam is small next to the fluid). A bubble's hint is the cell that
    holds it on this processor, or -1. phi and psi come from surfaces that
    every processor knows in full, so they need no communication; u (and the
    side of phi far from the surface) comes from the processor that holds the
    bubble, the lowest-numbered one if several do, and is reduced.

    Optionally the fields are blended in time between the previous and the
    current fluid time (weight 0: previous, 1: current).

SourceFiles
    meshFields.C

\*---------------------------------------------------------------------------*/

#ifndef frothSampling_meshFields_H
#define frothSampling_meshFields_H

#include "meshSampler.H"
#include "froth/Sampling.h"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace frothSampling
{

/*---------------------------------------------------------------------------*\
                         Class meshLiquid Declaration
\*---------------------------------------------------------------------------*/

class meshLiquid
:
    public ::froth::LiquidField
{
    const meshSampler& current_;

    //- The previous fluid time's sampler (time interpolation), or nullptr
    const meshSampler* previous_;

    //- Weight of the current fields in the blend
    scalar weight_;

    //- Sample velocity too (drag)
    bool withVelocity_;

    //- Sample at n points with the given sampler; cells: local or -1
    void sampleWith
    (
        const meshSampler& s,
        const UList<point>& x,
        const labelList& cells,
        scalarField& phi,
        vectorField& gradPhi,
        vectorField& u,
        const bool withU
    ) const;

public:

    meshLiquid(const meshSampler& current, const bool withVelocity)
    :
        current_(current),
        previous_(nullptr),
        weight_(1),
        withVelocity_(withVelocity)
    {}

    //- Blend with the previous time's fields
    void setTimeBlend(const meshSampler* previous, const scalar weight)
    {
        previous_ = previous;
        weight_ = weight;
    }

    virtual void sample
    (
        std::size_t n,
        const ::froth::Vec3* x,
        ::froth::Hint* hint,
        ::froth::Scalar* phi,
        ::froth::Vec3* gradPhi,
        ::froth::Vec3* u
    ) const;

    virtual void samplePhi
    (
        std::size_t n,
        const ::froth::Vec3* p,
        const ::froth::Hint* hint,
        ::froth::Scalar* phi
    ) const;
};


/*---------------------------------------------------------------------------*\
                          Class meshSolid Declaration
\*---------------------------------------------------------------------------*/

class meshSolid
:
    public ::froth::SolidField
{
    const meshSampler& sampler_;

    //- Beyond this distance psi is reported as this distance [m]
    scalar maxDistance_;

    typedef void (meshSampler::*distanceFunction)
    (
        const UList<point>&, const scalar, scalarField&, vectorField&
    ) const;

    //- Sample one of the sampler's wall distances
    void sampleWith
    (
        distanceFunction distance,
        std::size_t n,
        const ::froth::Vec3* x,
        ::froth::Scalar* dist,
        ::froth::Vec3* grad
    ) const;

public:

    meshSolid(const meshSampler& sampler, const scalar maxDistance)
    :
        sampler_(sampler),
        maxDistance_(maxDistance)
    {}

    //- psi: the distance to the solid patches
    virtual void sample
    (
        std::size_t n,
        const ::froth::Vec3* x,
        ::froth::Hint* hint,
        ::froth::Scalar* psi,
        ::froth::Vec3* gradPsi
    ) const;

    //- Whether the containing patches are the solid patches
    virtual bool containerIsSolid() const
    {
        return sampler_.containerIsSolid();
    }

    //- The distance to the containing patches (solids, other walls, empty,
    //- wedge, symmetry)
    virtual void sampleContainer
    (
        std::size_t n,
        const ::froth::Vec3* x,
        ::froth::Hint* hint,
        ::froth::Scalar* dist,
        ::froth::Vec3* grad
    ) const;
};


//- Cells of the points on this processor (walking from the hints), and
//- which processor holds each point (lowest one, -1 if none)
void locateAll
(
    const meshSampler& sampler,
    const UList<point>& x,
    labelList& cells,
    labelList& owner
);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace frothSampling
} // End namespace Foam

#endif
