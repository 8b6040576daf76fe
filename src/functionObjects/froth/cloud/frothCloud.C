/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
    froth: the bubbles as a registered OpenFOAM cloud.
\*---------------------------------------------------------------------------*/

#include "frothCloud.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTemplateTypeNameAndDebug(Cloud<frothParticle>, 0);
    defineTypeNameAndDebug(frothCloud, 0);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::frothCloud::frothCloud
(
    const polyMesh& mesh,
    const word& cloudName,
    const scalar rhoGas
)
:
    Cloud<frothParticle>(mesh, cloudName, false),
    kinematicCloud(),
    rhoGas_(rhoGas),
    mesh_(refCast<const fvMesh>(mesh))
{
    frothParticle::readFields(*this);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::frothCloud::set
(
    const UList<point>& positions,
    const labelUList& cells,
    const labelUList& ids,
    const UList<frothParticle::bubbleData>& data
)
{
    clear();
    forAll(positions, i)
    {
        auto* p = new frothParticle(pMesh(), positions[i], cells[i], data[i]);
        p->origId() = ids[i];
        addParticle(p);
    }
}


Foam::scalar Foam::frothCloud::massInSystem() const
{
    scalar m = 0;
    for (const frothParticle& p : *this)
    {
        m += rhoGas_*p.data().V0;
    }
    return returnReduce(m, sumOp<scalar>());
}


Foam::vector Foam::frothCloud::linearMomentumOfSystem() const
{
    vector mU(Zero);
    for (const frothParticle& p : *this)
    {
        mU += rhoGas_*p.data().V0*p.data().U;
    }
    return returnReduce(mU, sumOp<vector>());
}


Foam::scalar Foam::frothCloud::linearKineticEnergyOfSystem() const
{
    scalar e = 0;
    for (const frothParticle& p : *this)
    {
        e += 0.5*rhoGas_*p.data().V0*magSqr(p.data().U);
    }
    return returnReduce(e, sumOp<scalar>());
}


Foam::scalar Foam::frothCloud::sumDiameterPower(const label power) const
{
    scalar s = 0;
    for (const frothParticle& p : *this)
    {
        s += pow(p.data().d, power);
    }
    return returnReduce(s, sumOp<scalar>());
}


Foam::scalar Foam::frothCloud::Dij(const label i, const label j) const
{
    const scalar si = sumDiameterPower(i);
    const scalar sj = sumDiameterPower(j);
    if (i == j || sj < VSMALL)
    {
        return 0;
    }
    return pow(si/sj, 1.0/(i - j));
}


Foam::scalar Foam::frothCloud::Dmax() const
{
    scalar d = 0;
    for (const frothParticle& p : *this)
    {
        d = max(d, p.data().d);
    }
    return returnReduce(d, maxOp<scalar>());
}


Foam::tmp<Foam::volScalarField> Foam::frothCloud::volumeFraction
(
    const word& fieldName
) const
{
    tmp<volScalarField> tf
    (
        new volScalarField
        (
            IOobject
            (
                name() + ":" + fieldName,
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh_,
            dimensionedScalar(dimless, Zero)
        )
    );
    scalarField& f = tf.ref().primitiveFieldRef();
    for (const frothParticle& p : *this)
    {
        f[p.cell()] += p.data().V0;
    }
    f /= mesh_.V();
    tf.ref().correctBoundaryConditions();
    return tf;
}


const Foam::tmp<Foam::volScalarField> Foam::frothCloud::vDotSweep() const
{
    tmp<volScalarField> tf(volumeFraction("vDotSweep"));
    tf.ref().primitiveFieldRef() = 0;
    tf.ref().dimensions().reset(dimless/dimTime);
    return tf;
}


const Foam::tmp<Foam::volScalarField> Foam::frothCloud::theta() const
{
    return volumeFraction("theta");
}


const Foam::tmp<Foam::volScalarField> Foam::frothCloud::alpha() const
{
    tmp<volScalarField> tf(volumeFraction("alpha"));
    tf.ref().primitiveFieldRef() = 1 - tf().primitiveField();
    return tf;
}


const Foam::tmp<Foam::volScalarField> Foam::frothCloud::rhoEff() const
{
    tmp<volScalarField> tf(volumeFraction("rhoEff"));
    tf.ref().primitiveFieldRef() *= rhoGas_;
    tf.ref().dimensions().reset(dimDensity);
    return tf;
}


void Foam::frothCloud::writeObjects(objectRegistry& obr) const
{
    frothParticle::writeObjects(*this, obr);
}


// ************************************************************************* //
