/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
Namespace
    Foam::frothSampling

Description
    Which patches hold the bubbles in, beyond the wall patches.

    Many cases close a container with patches of type patch: OpenFOAM's
    sloshing tanks have one patch "walls" of type patch with a
    movingWallVelocity condition. A patch whose velocity condition lets no
    fluid through (noSlip, slip, partialSlip, moving, rotating or
    translating wall velocities, or a fixed zero velocity) is a wall to the
    bubbles: they stay in, held by it where it is now. Periodic (cyclic)
    patches are refused at read time: the foam is not periodic, and a bubble
    crossing one would be lost.

SourceFiles
    containerPatches.C

\*---------------------------------------------------------------------------*/

#ifndef frothSampling_containerPatches_H
#define frothSampling_containerPatches_H

#include "fvMesh.H"
#include "volFieldsFwd.H"
#include "HashSet.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace frothSampling
{

//- Patches that are not walls but whose condition on U lets no fluid
//- through (all processors agree)
labelHashSet closedPatches(const volVectorField& U);

//- Stop with a FatalIOError on dict if the mesh has a periodic patch (a
//- coupled patch with a translation or rotation, not a processor patch)
void checkNotPeriodic(const fvMesh& mesh, const dictionary& dict, const word& name);

} // End namespace frothSampling
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif
