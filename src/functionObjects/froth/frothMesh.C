/*---------------------------------------------------------------------------*\
    SPDX-License-Identifier: GPL-3.0-or-later
    Copyright froth authors
-------------------------------------------------------------------------------
    froth: the mesh's boundaries and changes (motion, adaptive refinement),
    and the rotating frames of MRF zones.
\*---------------------------------------------------------------------------*/

#include "froth.H"
#include "frothCloud.H"
#include "meshSampler.H"
#include "containerPatches.H"
#include "volFields.H"
#include "wallPolyPatch.H"
#include "mapPolyMesh.H"
#include "IOMRFZoneList.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::frothFunctionObject::addClosedPatches(const volVectorField& U)
{
    closedPatchesFound_ = true;
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    const labelHashSet closed(frothSampling::closedPatches(U));

    labelHashSet added;
    for (const label patchi : closed)
    {
        if (!sampler_->containingPatches().found(patchi))
        {
            added.insert(patchi);
        }
    }
    if (added.size())
    {
        sampler_->addContainingPatches(added, defaultSolids_);
        if (previousSampler_.valid())
        {
            previousSampler_->addContainingPatches(added, defaultSolids_);
        }
        Log << type() << " " << name() << ": patches";
        for (const label patchi : added.sortedToc())
        {
            Log << " " << pbm[patchi].name() << " ("
                << U.boundaryField()[patchi].type() << ")";
        }
        Log << " are of type patch, but their conditions on " << U.name()
            << " let no fluid through: treated as walls"
            << (defaultSolids_ ? " and solids" : " (not solids: solidPatches)")
            << nl;
    }

    // Anything but empty, wedge and symmetry planes holds bubbles in.
    bool held = false;
    for (const label patchi : sampler_->containingPatches())
    {
        const word& t = pbm[patchi].type();
        if (t != "empty" && t != "wedge" && t != "symmetry" && t != "symmetryPlane")
        {
            held = true;
        }
    }
    if (!held)
    {
        Log << type() << " " << name() << ": no wall patch, and no patch "
            << "whose condition on " << U.name() << " closes it: nothing "
            << "holds the bubbles in; a bubble that reaches the boundary "
            << "leaves the domain (counted as left)" << nl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::volVectorField*
Foam::functionObjects::frothFunctionObject::relativeVelocity
(
    const volVectorField& U,
    autoPtr<volVectorField>& store
)
{
    // The solver's MRF zones (interFoam registers them as MRFProperties).
    // In a zone the mesh is fixed in the rotating frame, the solver's U is
    // the absolute velocity and alpha moves with the relative flux: the
    // bubbles, held by the zone's walls where the mesh has them, move with
    // U - Omega x (x - origin) (zero on the rotating walls). The frame's
    // forces (centrifugal, Coriolis) on the bubbles are not modelled.
    const IOMRFZoneList* IOMRF = mesh_.findObject<IOMRFZoneList>("MRFProperties");
    const MRFZoneList* MRF = IOMRF;
    if (!MRF || !MRF->active())
    {
        store.clear();
        return &U;
    }
    if (!MRFReported_)
    {
        MRFReported_ = true;
        Log << type() << " " << name() << ": MRF zones ("
            << mesh_.time().constant()/IOMRF->name() << "):";
        for (const MRFZone& zone : *MRF)
        {
            if (zone.active())
            {
                Log << " " << zone.name() << " (Omega " << zone.Omega() << ")";
            }
        }
        Log << "; the bubbles in them move with " << U.name()
            << " relative to the rotating frame (no frame forces)" << nl;
    }
    store.reset
    (
        new volVectorField
        (
            IOobject
            (
                U.name() + "Relative",
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            tmp<volVectorField>(U)
        )
    );
    MRF->makeRelative(store.ref());
    return store.get();
}


void Foam::functionObjects::frothFunctionObject::updateMesh(const mapPolyMesh&)
{
    // Called after the topology change and before OpenFOAM maps the fields
    // and the clouds. The foam holds the bubbles (positions in space, not
    // cells), so the registered cloud is emptied here, leaving nothing for
    // Cloud::autoMap to relocate, and refilled from the foam, with the new
    // cells, at the next step. The sampler rebuilds its searches then
    // (topoChanging()); the bubbles' cell hints are only where a search
    // starts.
    if (cloud_.valid())
    {
        cloud_->clear();
        cloud_->storeGlobalPositions();
    }
    meshChanged_ = true;
}


void Foam::functionObjects::frothFunctionObject::movePoints(const polyMesh&)
{
    // The searches and walls are rebuilt at the next step.
    meshChanged_ = true;
}


// ************************************************************************* //
