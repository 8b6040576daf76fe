/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
    froth: the patches that hold the bubbles in.
\*---------------------------------------------------------------------------*/

#include "containerPatches.H"
#include "volFields.H"
#include "wallPolyPatch.H"
#include "coupledPolyPatch.H"
#include "processorPolyPatch.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::labelHashSet Foam::frothSampling::closedPatches(const volVectorField& U)
{
    // Conditions that let no fluid through whatever their values.
    static const wordHashSet closedTypes
    ({
        "noSlip", "slip", "partialSlip", "movingWallVelocity",
        "movingWallSlipVelocity", "rotatingWallVelocity",
        "translatingWallVelocity"
    });
    // Fixed values that close a patch when zero (on a static mesh).
    static const wordHashSet fixedTypes({"fixedValue", "uniformFixedValue"});

    const fvMesh& mesh = U.mesh();
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();

    // Per patch: faces on some processor, and open on some processor.
    labelList hasFaces(pbm.size(), 0), open(pbm.size(), 0);
    forAll(U.boundaryField(), patchi)
    {
        const fvPatchVectorField& pf = U.boundaryField()[patchi];
        const polyPatch& pp = pbm[patchi];
        if (isA<wallPolyPatch>(pp) || pp.coupled() || pp.empty())
        {
            // Walls are walls already; no faces here: no vote.
            continue;
        }
        hasFaces[patchi] = 1;
        bool isClosed = closedTypes.found(pf.type());
        if (!isClosed && fixedTypes.found(pf.type()) && !mesh.moving())
        {
            isClosed = (max(mag(pf)) < VSMALL);
        }
        open[patchi] = !isClosed;
    }
    Pstream::listCombineGather(hasFaces, maxEqOp<label>());
    Pstream::listCombineScatter(hasFaces);
    Pstream::listCombineGather(open, maxEqOp<label>());
    Pstream::listCombineScatter(open);

    labelHashSet closed;
    forAll(open, patchi)
    {
        const polyPatch& pp = pbm[patchi];
        if (hasFaces[patchi] && !open[patchi] && !isA<wallPolyPatch>(pp) && !pp.coupled())
        {
            closed.insert(patchi);
        }
    }
    return closed;
}


void Foam::frothSampling::checkNotPeriodic
(
    const fvMesh& mesh,
    const dictionary& dict,
    const word& name
)
{
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        const coupledPolyPatch* cpp = isA<coupledPolyPatch>(pp);
        if (!cpp || isA<processorPolyPatch>(pp))
        {
            continue;
        }
        bool periodic = cpp->separated() || !cpp->parallel();
        reduce(periodic, orOp<bool>());
        if (periodic)
        {
            FatalIOErrorInFunction(dict)
                << "froth '" << name << "': patch '" << pp.name() << "' is "
                << pp.type() << ", a periodic boundary ("
                << (cpp->separated() ? "a translation" : "a rotation")
                << " maps it onto its neighbour): the foam is not periodic, so a bubble crossing it would be "
                << "lost and bubbles on its two sides would not touch." << nl
                << "    Make it a wall or an outlet to run froth on this case."
                << nl << exit(FatalIOError);
        }
    }
}


// ************************************************************************* //
