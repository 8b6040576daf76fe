/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
    froth: the core's liquid and solid fields on an OpenFOAM mesh.
\*---------------------------------------------------------------------------*/

#include "meshFields.H"
#include "Pstream.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{
    inline Foam::point toPoint(const froth::Vec3& v)
    {
        return Foam::point(v.x(), v.y(), v.z());
    }

    inline froth::Vec3 toVec3(const Foam::vector& v)
    {
        return froth::Vec3(v.x(), v.y(), v.z());
    }
}


void Foam::frothSampling::locateAll
(
    const meshSampler& sampler,
    const UList<point>& x,
    labelList& cells,
    labelList& owner
)
{
    owner.setSize(x.size());
    forAll(x, i)
    {
        cells[i] = sampler.locate(x[i], cells[i]);
        owner[i] = (cells[i] >= 0) ? Pstream::myProcNo() : labelMax;
    }
    if (Pstream::parRun())
    {
        Pstream::listCombineGather(owner, minEqOp<label>());
        Pstream::listCombineScatter(owner);
    }
    for (label& o : owner)
    {
        if (o == labelMax)
        {
            o = -1;
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::frothSampling::meshLiquid::sampleWith
(
    const meshSampler& s,
    const UList<point>& x,
    const labelList& cells,
    scalarField& phi,
    vectorField& gradPhi,
    vectorField& u,
    const bool withU
) const
{
    // From the processor holding each point (cells >= 0 there only): the
    // side of the surface (for points beyond the band) and u. One packed
    // reduction: [side, ux, uy, uz] per point.
    const label n = x.size();
    scalarField alpha(n, 0);
    s.sampleAlpha(x, cells, alpha);
    vectorField uLocal;
    if (withU)
    {
        s.sampleU(x, cells, uLocal);
    }
    const label w = withU ? 4 : 1;
    scalarField packed(w*n, 0);
    forAll(x, i)
    {
        if (cells[i] >= 0)
        {
            packed[w*i] = (alpha[i] > 0.5) ? -1 : 1;
            if (withU)
            {
                packed[w*i + 1] = uLocal[i].x();
                packed[w*i + 2] = uLocal[i].y();
                packed[w*i + 3] = uLocal[i].z();
            }
        }
    }
    if (Pstream::parRun())
    {
        Pstream::listCombineGather(packed, plusEqOp<scalar>());
        Pstream::listCombineScatter(packed);
    }
    scalarField side(n);
    forAll(side, i)
    {
        // Held by no processor: outside the mesh, gas.
        side[i] = (packed[w*i] == 0) ? 1 : packed[w*i];
    }
    s.samplePhi(x, labelList(n, -1), side, phi, gradPhi);

    if (withU)
    {
        u.setSize(n);
        forAll(u, i)
        {
            u[i] = vector(packed[w*i + 1], packed[w*i + 2], packed[w*i + 3]);
        }
    }
}


void Foam::frothSampling::meshLiquid::sample
(
    std::size_t n,
    const ::froth::Vec3* x,
    ::froth::Hint* hint,
    ::froth::Scalar* phi,
    ::froth::Vec3* gradPhi,
    ::froth::Vec3* u
) const
{
    pointField pts(static_cast<label>(n));
    labelList cells(static_cast<label>(n));
    for (label i = 0; i < label(n); ++i)
    {
        pts[i] = toPoint(x[i]);
        cells[i] = label(hint[i]);
    }
    labelList owner;
    locateAll(current_, pts, cells, owner);
    for (label i = 0; i < label(n); ++i)
    {
        hint[i] = cells[i];
        // A point held by a lower processor contributes from there only.
        if (owner[i] != Pstream::myProcNo())
        {
            cells[i] = -1;
        }
    }

    const bool withU = withVelocity_ && u;
    scalarField ph;
    vectorField gph, uu;
    sampleWith(current_, pts, cells, ph, gph, uu, withU);

    if (previous_ && weight_ < 1)
    {
        // Locating in the previous mesh: the same cells unless it moved.
        scalarField ph0;
        vectorField gph0, uu0;
        sampleWith(*previous_, pts, cells, ph0, gph0, uu0, withU);
        const scalar w = weight_;
        ph = w*ph + (1 - w)*ph0;
        gph = w*gph + (1 - w)*gph0;
        if (withU)
        {
            uu = w*uu + (1 - w)*uu0;
        }
    }

    for (label i = 0; i < label(n); ++i)
    {
        phi[i] = ph[i];
        gradPhi[i] = toVec3(gph[i]);
        if (u)
        {
            u[i] = withU ? toVec3(uu[i]) : ::froth::Vec3::Zero();
        }
    }
}


void Foam::frothSampling::meshLiquid::samplePhi
(
    std::size_t n,
    const ::froth::Vec3* p,
    const ::froth::Hint*,
    ::froth::Scalar* phi
) const
{
    // Sphere samples are within a radius of a surface bubble's centre,
    // which is within a radius of the surface: within two radii, a quarter
    // of the band, where phi comes from the gathered surface alone (no
    // communication). The tighter search bound is what makes it cheap.
    pointField pts(static_cast<label>(n));
    for (label i = 0; i < label(n); ++i)
    {
        pts[i] = toPoint(p[i]);
    }
    scalarField ph;
    vectorField gph;
    const scalarField gas(label(n), 1.0);
    current_.samplePhi
    (
        pts, labelList(label(n), -1), gas, ph, gph, 0.5*current_.band()
    );
    if (previous_ && weight_ < 1)
    {
        scalarField ph0;
        vectorField gph0;
        previous_->samplePhi
        (
            pts, labelList(label(n), -1), gas, ph0, gph0, 0.5*previous_->band()
        );
        ph = weight_*ph + (1 - weight_)*ph0;
    }
    for (label i = 0; i < label(n); ++i)
    {
        phi[i] = ph[i];
    }
}


void Foam::frothSampling::meshSolid::sample
(
    std::size_t n,
    const ::froth::Vec3* x,
    ::froth::Hint*,
    ::froth::Scalar* psi,
    ::froth::Vec3* gradPsi
) const
{
    sampleWith(&meshSampler::samplePsi, n, x, psi, gradPsi);
}


void Foam::frothSampling::meshSolid::sampleContainer
(
    std::size_t n,
    const ::froth::Vec3* x,
    ::froth::Hint*,
    ::froth::Scalar* dist,
    ::froth::Vec3* grad
) const
{
    sampleWith(&meshSampler::sampleContainer, n, x, dist, grad);
}


void Foam::frothSampling::meshSolid::sampleWith
(
    distanceFunction distance,
    std::size_t n,
    const ::froth::Vec3* x,
    ::froth::Scalar* dist,
    ::froth::Vec3* grad
) const
{
    pointField pts(static_cast<label>(n));
    for (label i = 0; i < label(n); ++i)
    {
        pts[i] = toPoint(x[i]);
    }
    scalarField d;
    vectorField g;
    (sampler_.*distance)(pts, maxDistance_, d, g);
    for (label i = 0; i < label(n); ++i)
    {
        dist[i] = d[i];
        grad[i] = toVec3(g[i]);
    }
}


// ************************************************************************* //
